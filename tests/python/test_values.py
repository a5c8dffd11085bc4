"""Changing a model from Python by the scenario's names, with the reader's checks on assignment."""

import pytest

from conftest import SAMPLE_DECK, SAMPLE_SCENARIO


def test_read_values_in_card_units(hsri3d):
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    assert s.belts["left_shoulder"].slack == 0.5  # "0.5 in"
    assert s.belts["left_shoulder"].anchor == [0.0, -9.5, 0.0]
    assert s.contacts["seat_cushion"].k1 == 250.0
    assert s.contacts["seat_cushion"].origin == "in_front"
    assert s.belts["left_shoulder"].unused is False
    assert s.integration.max_step == 0.0005
    assert "left_shoulder" in s.belts and "nothing" not in s.belts
    assert "slack" in s.belts["left_shoulder"].keys()


def test_si_values_read_in_card_units(hsri3d):
    s = hsri3d.loads(SAMPLE_SCENARIO.read_text().replace("slack: 0.5 in", "slack: 12.7 mm", 1))
    assert s.belts["left_shoulder"].slack == pytest.approx(0.5, rel=1e-15)


def test_change_by_name_changes_the_model(hsri3d, np):
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    s.belts["left_shoulder"].slack = 1.0
    s.contacts["seat_cushion"].k1 = 300.0
    assert s.changed
    assert s.belts["left_shoulder"].slack == 1.0
    assert s.contacts["seat_cushion"].k1 == 300.0
    assert "slack: 1 in" in s.to_yaml()
    # The same change made in the file's text gives the same Model: the same run, bit for bit.
    text = SAMPLE_SCENARIO.read_text()
    text = text.replace("    slack: 0.5 in", "    slack: 1 in", 1)
    text = text.replace("    k1: 250 lb/in", "    k1: 300 lb/in", 1)
    by_text = hsri3d.run(hsri3d.loads(text))
    by_name = hsri3d.run(s)
    for key, values in by_text.channels.items():
        assert np.array_equal(by_name.channels[key], values), key
    # ... and a different run from the file's: more slack, the left shoulder belt loads later.
    original = hsri3d.run(str(SAMPLE_SCENARIO))
    assert not np.array_equal(original.channels["head_x_disp"], by_name.channels["head_x_disp"])


def test_value_with_unit_and_key_path(hsri3d):
    s = hsri3d.read(str(SAMPLE_DECK))  # a deck, held as its scenario in the report's units
    s.set("belts.left_shoulder.slack", "25.4 mm")
    assert s.get("belts.left_shoulder.slack") == pytest.approx(1.0, rel=1e-15)
    s.set("belts.left_shoulder.anchor[1]", -10.0)
    assert s.belts["left_shoulder"].anchor == [0.0, -10.0, 0.0]
    s.belts["left_shoulder"].anchor = (1.0, -9.0, 0.5)
    assert s.belts["left_shoulder"].anchor == [1.0, -9.0, 0.5]
    s.belts["left_shoulder"].unused = True
    assert s.belts["left_shoulder"].unused is True
    assert s.model().title == s.title


def test_range_check_on_assignment(hsri3d):
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    before = s.to_yaml()
    with pytest.raises(hsri3d.Error) as caught:
        s.belts["left_shoulder"].damping = -1.0  # M card field 5: not negative
    e = caught.value
    assert e.key == "belts.left_shoulder.damping"
    assert "negative" in e.message
    assert e.line is not None and e.file == str(SAMPLE_SCENARIO)
    # Refused: the scenario is as it was.
    assert s.to_yaml() == before and not s.changed
    assert s.belts["left_shoulder"].damping == 1.0
    s.belts["left_shoulder"].slack = -0.25  # a negative slack preloads the belt: accepted
    assert s.belts["left_shoulder"].slack == -0.25


def test_unknown_and_wrong_keys(hsri3d):
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    with pytest.raises(AttributeError) as caught:
        s.belts["left_shoulder"].slak
    assert "did you mean slack" in str(caught.value)
    with pytest.raises(KeyError):
        s.belts["left_shoulderr"]
    # A new key the reader does not know: refused with its "did you mean".
    with pytest.raises(hsri3d.Error) as refused:
        s.belts["left_shoulder"].slak = 1.0
    assert "slack" in str(refused.value)
    # A unit of the wrong quantity.
    with pytest.raises(hsri3d.Error):
        s.belts["left_shoulder"].slack = "3 lb"
    with pytest.raises(TypeError):
        s.belts["left_shoulder"].slack = object()


def test_later_runs_of_a_scenario(hsri3d, np):
    # examples/belt_slack_variants.yaml: the first run is the whole scenario, each later run
    # (runs:) says only what it changes; its left shoulder slack is 50 mm in run 2.
    from conftest import SOURCE_DIR
    s = hsri3d.read(str(SOURCE_DIR / "examples" / "belt_slack_variants.yaml"))
    assert len(s) == 3
    assert s.runs[0].belts["left_shoulder"].slack == pytest.approx(50 / 25.4, rel=1e-15)
    assert s.get("runs[1].belts.left_shoulder.slack") == pytest.approx(100 / 25.4, rel=1e-15)
    before = [m.title for m in s.decks]
    s.runs[0].belts["left_shoulder"].slack = "0 mm"  # run 2 now has the slack of run 1
    s.runs[0].title = "FRONTAL 48 KM/H, 3-POINT BELT, SHOULDER SLACK 0 MM, AGAIN"
    assert [m.title for m in s.decks] == [before[0], s.runs[0].title, before[2]]
    first, second = hsri3d.run(s, deck=1), hsri3d.run(s, deck=2)
    assert np.array_equal(first.channels["head_x_disp"], second.channels["head_x_disp"])
    with pytest.raises(IndexError):
        s.runs[5]


def test_copy_changes_on_its_own(hsri3d):
    import copy
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    for variant in (s.copy(), copy.copy(s), copy.deepcopy(s)):
        variant.belts["left_shoulder"].slack = 2.0
        assert variant.belts["left_shoulder"].slack == 2.0 and variant.changed
    assert s.belts["left_shoulder"].slack == 0.5 and not s.changed
