#!/usr/bin/env python3
"""Runs of the sample deck from Python: one run alone, then two runs in two threads, then N runs
in a pool of two threads (docs/python.md). The module releases the GIL while the engine works,
so on two free cores two threads finish in about the time of one run.

    PYTHONPATH=build/python python3 bench/python_threads.py [--repeat 3] [--runs 8]

Prints the best wall time of each of `repeat` tries and the speed-up of two threads over one
(2.0 is two runs in the time of one). A benchmark, not a test: take its figures on a quiet
machine.
"""

import argparse
import concurrent.futures
import hashlib
import os
import pathlib
import time

import hsri3d


def best(repeat, body):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        body()
        times.append(time.perf_counter() - start)
    return min(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--runs", type=int, default=8, help="runs for the pool of two threads")
    parser.add_argument("--deck", default=str(pathlib.Path(__file__).resolve().parents[1] /
                                              "examples" / "a045.deck"))
    a = parser.parse_args()
    model = hsri3d.read(a.deck).model()
    hsri3d.run(model)  # warm up

    one = best(a.repeat, lambda: hsri3d.run(model))
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        two = best(a.repeat, lambda: list(pool.map(hsri3d.run, [model, model])))
        many = best(a.repeat, lambda: list(pool.map(hsri3d.run, [model] * a.runs)))
    serial = best(1, lambda: [hsri3d.run(model) for _ in range(a.runs)])
    # A control that is known to release the GIL: when two threads of it do not finish in about
    # the time of one either, the machine has no two free cores now, and the figures above say
    # nothing of the module.
    data = b"x" * 50_000_000
    digest = lambda _: hashlib.sha256(data).digest()
    control_one = best(a.repeat, lambda: digest(0))
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        control_two = best(a.repeat, lambda: list(pool.map(digest, [0, 1])))
    print(f"cores: {os.cpu_count()}")
    print(f"one run:                     {one * 1000:8.1f} ms")
    print(f"two runs in two threads:     {two * 1000:8.1f} ms  (one run's time x {two / one:.2f})")
    print(f"{a.runs} runs, one after another: {serial * 1000:8.1f} ms")
    print(f"{a.runs} runs, pool of 2 threads: {many * 1000:8.1f} ms  (speed-up {serial / many:.2f})")
    print(f"control, sha256 (releases the GIL): two threads take one's time x "
          f"{control_two / control_one:.2f}")


if __name__ == "__main__":
    main()
