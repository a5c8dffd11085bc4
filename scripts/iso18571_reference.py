#!/usr/bin/env python3
"""Independent ISO/TS 18571 ratings for tests/correlation (plain Python, written from the
definitions in docs/test-data.md, sharing no code with correlation/iso18571.cpp): a crash pulse
against a distorted copy (2.3 ms late, 10 % larger, a 400 Hz ripple). Writes
tests/fixtures/correlation/iso18571_case.json.

    scripts/iso18571_reference.py
"""
import json
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DT = 1e-4


def pulse(t):
    v = 0.0
    if 0.02 < t < 0.08:
        v += 60.0 * math.sin(math.pi * (t - 0.02) / 0.06)
    if 0.08 < t < 0.11:
        v -= 12.0 * math.sin(math.pi * (t - 0.08) / 0.03)
    return v


def distorted(t):
    return 1.1 * pulse(t - 0.0023) + 0.8 * math.sin(2 * math.pi * 400 * t)


n = 1201
T = [pulse(k * DT) for k in range(n)]
C = [distorted(k * DT) for k in range(n)]

# corridor
norm = max(abs(x) for x in T)
inner, outer = 0.05 * norm, 0.5 * norm
z = 0.0
for a, b in zip(T, C):
    d = abs(a - b)
    z += 1.0 if d <= inner else (0.0 if d >= outer else ((outer - d) / (outer - inner)) ** 2)
Z = z / n


def pearson(a, b):
    ma, mb = sum(a) / len(a), sum(b) / len(b)
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / math.sqrt(saa * sbb)


mstar = 0.2 * n
best, shift = pearson(T, C), 0
for m in range(1, int(math.floor(mstar)) + 1):
    late = pearson(T[: n - m], C[m:])
    if late > best:
        best, shift = late, m
    early = pearson(T[m:], C[: n - m])
    if early > best:
        best, shift = early, -m
EP = 0.0 if abs(shift) >= mstar else (mstar - abs(shift)) / mstar
if shift >= 0:
    Ts, Cs = T[: n - shift], C[shift:]
else:
    Ts, Cs = T[-shift:], C[: n + shift]
L = len(Ts)

# dynamic time warping, full table restricted to the band |i - j| < r (i over C, j over T)
r = max(1, math.ceil(0.1 * L))
INF = float("inf")
acc = {}
for i in range(L):
    for j in range(max(0, i - r + 1), min(L, i + r)):
        cost = (Cs[i] - Ts[j]) ** 2
        if i == 0 and j == 0:
            acc[(i, j)] = cost
            continue
        prev = min(acc.get((i - 1, j), INF), acc.get((i, j - 1), INF), acc.get((i - 1, j - 1), INF))
        acc[(i, j)] = cost + prev
i = j = L - 1
num = abs(Cs[i] - Ts[j])
den = abs(Ts[j])
while i > 0 or j > 0:
    options = [(acc.get((i - 1, j), INF), i - 1, j), (acc.get((i, j - 1), INF), i, j - 1),
               (acc.get((i - 1, j - 1), INF), i - 1, j - 1)]
    best_cost = min(o[0] for o in options)
    _, i, j = next(o for o in options if o[0] == best_cost)
    num += abs(Cs[i] - Ts[j])
    den += abs(Ts[j])
em = num / den
EM = 0.0 if em >= 0.5 else (0.5 - em) / 0.5


def slope(x):
    m = len(x)
    d = [0.0] * m
    d[0] = (x[1] - x[0]) / DT
    d[-1] = (x[-1] - x[-2]) / DT
    for k in range(1, m - 1):
        d[k] = (x[k + 1] - x[k - 1]) / (2 * DT)
    out = []
    for k in range(m):
        h = min(4, k, m - 1 - k)
        out.append(sum(d[k - h: k + h + 1]) / (2 * h + 1))
    return out


sc, st = slope(Cs), slope(Ts)
es = sum(abs(a - b) for a, b in zip(sc, st)) / sum(abs(b) for b in st)
ES = 0.0 if es >= 2.0 else (2.0 - es) / 2.0
R = 0.4 * Z + 0.2 * EP + 0.2 * EM + 0.2 * ES
out = {"case": "pulse against 1.1 x pulse 2.3 ms late + 0.8 sin(2 pi 400 t), 0-0.12 s at 10 kHz",
       "corridor": Z, "phase": EP, "magnitude": EM, "slope": ES, "rating": R,
       "shift_samples": shift, "magnitude_error": em, "slope_error": es}
path = os.path.join(ROOT, "tests", "fixtures", "correlation", "iso18571_case.json")
with open(path, "w") as f:
    json.dump(out, f, indent=1)
    f.write("\n")
print(json.dumps(out, indent=1))
