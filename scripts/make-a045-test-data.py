#!/usr/bin/env python3
"""Writes examples/a045-test/, an ISO/TS 13499 (ISO-MME) data set made from the report's printed
Tables 11-14 of the sample run (data/reference/a045/*.csv), the only "test" there is for A-045.

Plain Python on purpose: this writer shares no code with hsri3d's, so reading the data set back
(tests/testdata, the README's example) checks the reader against an independent writer.
Values are converted to SI: the report's g is 386.4 in/s^2 (= 9.81456 m/s^2), lb to N, in-lb to
Nm, deg to rad. docs/test-data.md describes the data set.

    scripts/make-a045-test-data.py [OUTPUT_DIR]
"""
import csv
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REF = os.path.join(ROOT, "data", "reference", "a045")
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "examples", "a045-test")
NAME = "a045-test"

G = 386.4 * 0.0254  # m/s^2 per printed g
LB = 4.4482216152605  # N per lb
INLB = LB * 0.0254  # Nm per in-lb
DEG = math.pi / 180.0


def table(name):
    with open(os.path.join(REF, name + ".csv"), newline="") as f:
        return list(csv.DictReader(f))


def column(rows, *keys, factor=1.0):
    return [factor * sum(float(r[k]) for k in keys) for r in rows]


torso = table("torso_linear")
angles = table("relative_angles")
belts = table("belt_loads")
torques = table("joint_torques")
contacts = table("contacts")

# (code, name, unit, dimension, reference system, values, table)
channels = [
    ("11CHSTCG0000ACX0", "Torso c.g. acceleration X (vehicle axes), Table 11", "m/(s*s)", "AC",
     "global", column(torso, "x_accel_g", factor=G)),
    ("11CHSTCG0000ACZ0", "Torso c.g. acceleration Z (vehicle axes), Table 11", "m/(s*s)", "AC",
     "global", column(torso, "z_accel_g", factor=G)),
    ("11NECK000000ANY0", "Head relative pitch angle, Table 12", "rad", "AN", "local",
     column(angles, "head_pitch", factor=DEG)),
    ("11FEMRUP0000ANY0", "Legs relative pitch angle, Table 12", "rad", "AN", "local",
     column(angles, "legs_pitch", factor=DEG)),
    ("11SEBELE00B6FO00", "Left lap belt force, Table 13", "N", "FO", "local",
     column(belts, "left_lap", factor=LB)),
    ("11SEBERI00B6FO00", "Right lap belt force, Table 13", "N", "FO", "local",
     column(belts, "right_lap", factor=LB)),
    ("11NECK000000MOY0", "Neck pitch moment (elastic + stop), Table 13", "Nm", "MO", "local",
     column(torques, "el_neck_pitch", "st_neck_pitch", factor=INLB)),
    ("11FEMRUP0000MOY0", "Hip pitch moment (elastic + stop), Table 13", "Nm", "MO", "local",
     column(torques, "el_hip_pitch", "st_hip_pitch", factor=INLB)),
    ("11KNEE000000FO00", "Knee contact force (cushion + panel edge), Table 14", "N", "FO",
     "local", column(contacts, "knee_cushion_force", "knee_panedge_force", factor=LB)),
]

times = [float(r["time"]) for r in torso]
dt = (times[-1] - times[0]) / (len(times) - 1)
for rows in (angles, belts, torques, contacts):
    assert [float(r["time"]) for r in rows] == times


def line(key, value):
    return f"{key:<28}:{value}\n"


os.makedirs(os.path.join(OUT, "Channel"), exist_ok=True)
with open(os.path.join(OUT, NAME + ".mme"), "w", newline="\n") as f:
    f.write(line("Data format", "ISO-MME"))
    f.write(line("Version", "1.6"))
    f.write(line("Test number", NAME))
    f.write(line("Title", "2-D VS. 3-D COMPARISON. TEST NO. A-045, SATURATION TEST"))
    f.write(line("Laboratory name", "NOVALUE"))
    f.write(line("Type of the test", "printed output of the 1971 program (HSRI report Tables 11-14)"))
    f.write(line("Comments", "made by scripts/make-a045-test-data.py from data/reference/a045"))
    f.write(line("Comments", "values as printed (one print step, 5 ms), converted to SI"))
    f.write(line("Number of test objects", "1"))
with open(os.path.join(OUT, "Channel", NAME + ".chn"), "w", newline="\n") as f:
    f.write(line("Instrumentation standard", "NOVALUE"))
    f.write(line("Number of channels", len(channels)))
    for i, (code, name, *_rest) in enumerate(channels, 1):
        f.write(line(f"Name of channel {i:03}", f"{code} / {name}"))
for i, (code, name, unit, dim, system, values) in enumerate(channels, 1):
    with open(os.path.join(OUT, "Channel", f"{NAME}.{i:03}"), "w", newline="\n") as f:
        f.write(line("Channel code", code))
        f.write(line("Name of the channel", name))
        f.write(line("Channel frequency class", "NOVALUE"))
        f.write(line("Reference system", system))
        f.write(line("Data source", "printed table"))
        f.write(line("Unit", unit))
        f.write(line("Dimension", dim))
        f.write(line("Reference channel", "implicit"))
        f.write(line("Time of first sample", f"{times[0]:.6E}"))
        f.write(line("Sampling interval", f"{dt:.6E}"))
        f.write(line("Number of samples", len(values)))
        f.write(line("Data status", "ok"))
        for v in values:
            f.write(f"{v:.6E}\n")
print(f"{OUT}: {len(channels)} channels, {len(times)} samples at {dt} s")
