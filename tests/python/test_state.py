"""State and continuation: simulate(model, until) and continue_run(state, until) give the same
results, bit for bit, as one run (the engine's snapshot contract)."""

import pytest

from conftest import SAMPLE_DECK


def test_continued_run_equals_one_run(hsri3d, sample_result, np):
    m = hsri3d.read(str(SAMPLE_DECK)).model()
    half = hsri3d.simulate(m, until=0.1)
    assert half.time == pytest.approx(0.1, abs=1e-12) and not half.ended
    whole = hsri3d.continue_run(half, until=0.2)
    assert whole.ended and whole.time == pytest.approx(0.2, abs=1e-12)
    r = whole.result()
    assert r.completed
    for key, values in sample_result.channels.items():
        assert np.array_equal(r.channels[key], values), key
    assert r.statistics == sample_result.statistics
    assert r.injury == sample_result.injury


def test_state_stays_usable(hsri3d, sample_result, np):
    m = hsri3d.read(str(SAMPLE_DECK)).model()
    s = hsri3d.simulate(m, 0.05)
    a = hsri3d.continue_run(s, 0.12)
    b = hsri3d.continue_run(s)  # to T_max, from the same state
    assert s.time == pytest.approx(0.05, abs=1e-12)  # the state given did not move
    assert a.time == pytest.approx(0.12, abs=1e-12)
    part = s.result()
    assert not part.completed and part.time.shape == (11,)  # 0, 0.005, ..., 0.05
    rb = b.result()
    ra = hsri3d.continue_run(a).result()  # 0.05 -> 0.12 -> 0.2
    for key, values in sample_result.channels.items():
        assert np.array_equal(rb.channels[key], values), key
        assert np.array_equal(ra.channels[key], values), key
    # The first part is the beginning of the whole run.
    assert np.array_equal(part.channels["head_x_disp"], sample_result.channels["head_x_disp"][:11])


def test_until_past_the_end_and_bad_until(hsri3d):
    m = hsri3d.read(str(SAMPLE_DECK)).model()
    s = hsri3d.simulate(m, until=5.0)
    assert s.ended and s.time == pytest.approx(0.2, abs=1e-12)
    with pytest.raises(ValueError):
        hsri3d.simulate(m, until=float("nan"))
