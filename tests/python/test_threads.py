"""Runs in a thread pool: the GIL is released while the engine works, so runs go on at once
(bench/python_threads.py measures how much faster); here, that threaded runs give the results
of a run alone, and that Python threads keep running while a run goes."""

import concurrent.futures
import sys
import threading
import time

from conftest import SAMPLE_DECK


def test_threaded_runs_equal_a_run_alone(hsri3d, sample_result, np):
    m = hsri3d.read(str(SAMPLE_DECK)).model()
    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        results = list(pool.map(lambda _: hsri3d.run(m), range(4)))
    for r in results:
        for key, values in sample_result.channels.items():
            assert np.array_equal(r.channels[key], values), key


def test_python_runs_while_the_engine_does(hsri3d):
    # With a switch interval far longer than a run, the GIL changes hands only where a thread
    # gives it up: the counting thread at each sleep(0), the engine when it releases it. Were the
    # GIL held for the whole run, the count could not move between the two readings.
    m = hsri3d.read(str(SAMPLE_DECK)).model()
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1
            time.sleep(0)

    interval = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    t = threading.Thread(target=count)
    try:
        t.start()
        while counter[0] == 0:
            time.sleep(0)
        before = counter[0]
        hsri3d.run(m)
        after = counter[0]
    finally:
        stop.set()
        t.join()
        sys.setswitchinterval(interval)
    assert after > before
