"""Reading decks and scenarios from Python, and the errors the command line prints."""

import pytest

from conftest import SAMPLE_DECK, SAMPLE_SCENARIO, SOURCE_DIR


def test_read_deck(hsri3d):
    s = hsri3d.read(str(SAMPLE_DECK))
    assert s.kind == "deck"
    assert len(s) == 1
    m = s.model()
    assert m.title.startswith("2-D VS. 3-D COMPARISON")
    assert m.deck_number == 1
    # R card of the sample deck: print every 0.005 s to 0.2 s, steps of at most 0.0005 s.
    assert m.dt_print == pytest.approx(0.005, abs=1e-12)
    assert m.t_max == pytest.approx(0.2, abs=1e-12)
    assert m.dt_max == pytest.approx(0.0005, abs=1e-12)
    # A deck is held as its scenario in the report's units.
    assert s.to_yaml().startswith("hsri3d_scenario: 1")


def test_read_scenario_and_path_like(hsri3d):
    s = hsri3d.read(SAMPLE_SCENARIO)  # a pathlib.Path
    assert s.kind == "scenario"
    assert s.title == "2-D VS. 3-D COMPARISON. TEST NO. A-045, SATURATION TEST"
    assert s.belts["left_shoulder"].slack == pytest.approx(0.5, abs=0)


def test_loads_deck_and_scenario(hsri3d):
    deck_text = SAMPLE_DECK.read_text()
    d = hsri3d.loads(deck_text, kind="deck", name="a045.deck")
    assert d.kind == "deck" and d.source == "a045.deck"
    s = hsri3d.loads(SAMPLE_SCENARIO.read_text())  # told apart by the content
    assert s.kind == "scenario"
    assert d.model().title == s.model().title
    with pytest.raises(ValueError):
        hsri3d.loads(deck_text, kind="cards")


def test_several_decks(hsri3d):
    s = hsri3d.read(str(SOURCE_DIR / "tests" / "fixtures" / "decks" / "variants.deck"))
    assert len(s) == len(s.decks) > 1
    assert [m.deck_number for m in s.decks] == list(range(1, len(s) + 1))
    with pytest.raises(IndexError):
        s.model(len(s) + 1)


def test_deck_error_names_file_line_card_field(hsri3d):
    lines = SAMPLE_DECK.read_text().splitlines()
    # The first L card (belt): field 2 (columns 11-20) is the anchor's x; put text there.
    i = next(n for n, line in enumerate(lines) if line.startswith("L"))
    lines[i] = lines[i][:10] + "   1,4    " + lines[i][20:]
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.loads("\n".join(lines) + "\n", name="bad.deck")
    e = caught.value
    assert isinstance(e, Exception)
    assert e.file == "bad.deck"
    assert e.line == i + 1
    assert e.card == "L"
    assert e.field == 2
    assert "anchor" in e.field_meaning
    assert "1,4" in e.message
    assert e.diagnostics and e.diagnostics[0]["line"] == i + 1
    # str(error) is what the program prints: "bad.deck:LINE: error: card L field 2 ..."
    assert f"bad.deck:{i + 1}:" in str(e)


def test_scenario_error_names_key_path(hsri3d):
    # A belt's saturation force may not be negative (M card's saturation card, field 1).
    bad = SAMPLE_SCENARIO.read_text().replace("saturation_force: 1400 lb", "saturation_force: -1 lb")
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.loads(bad, name="bad.yaml")
    e = caught.value
    assert e.file == "bad.yaml"
    assert e.key == "belts.left_shoulder.saturation_force"
    assert e.line == bad.splitlines().index("    saturation_force: -1 lb") + 1
    assert e.message


def test_missing_file(hsri3d, tmp_path):
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.read(str(tmp_path / "none.deck"))
    assert caught.value.file == str(tmp_path / "none.deck")
    assert "cannot open" in caught.value.message


def test_misspelt_key_fixture(hsri3d):
    path = SOURCE_DIR / "tests" / "fixtures" / "scenarios" / "misspelt_key.yaml"
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.read(str(path))
    assert "did you mean" in str(caught.value)
    assert caught.value.file == str(path)
    assert caught.value.line >= 1
