"""Running the sample deck from Python: the report's agreement figures, the channels as NumPy
arrays against the CSV the run writes, the files against those of `hsri3d run`, pandas."""

import csv
import json
import subprocess

import pytest

from conftest import REFERENCE_DIR, SAMPLE_DECK, SAMPLE_SCENARIO, require_module


def test_sample_run_completes(sample_result, np):
    r = sample_result
    assert r.completed and r.stop_reason == ""
    assert r.stop_time == pytest.approx(0.2, abs=1e-12)
    assert isinstance(r.time, np.ndarray) and r.time.shape == (41,)
    assert r.time[-1] == pytest.approx(0.2, abs=1e-12)
    assert np.allclose(np.diff(r.time), 0.005, atol=1e-12)
    assert r.statistics["steps"] > 400  # 0.2 s at 0.0005 s and finer


def test_first_row_of_table_11(sample_result):
    # Table 11 at t = 0: torso accelerations in g, as the C++ regression test checks them.
    c, u = sample_result.channels, sample_result.units
    assert u["torso_x_accel"] == "g"
    assert c["torso_x_accel"][0] == pytest.approx(-0.2154, abs=0.00005)
    assert c["torso_z_accel"][0] == pytest.approx(0.5063, abs=0.00005)


def test_agreement_with_the_report(sample_result):
    # The figures of tests/regression/a045_test.cpp: 4140 printed values compared (the 124 scan
    # slips of slips.csv excluded), at least 85 % within one unit of the last printed digit and
    # 95 % within five.
    a = sample_result.agreement(str(REFERENCE_DIR))
    assert a["values"] == 4140
    assert a["slips"] == 124
    assert a["share_within_one"] >= 0.85
    assert a["share_within_five"] >= 0.95
    assert sum(c["values"] for c in a["columns"]) == a["values"]
    assert sum(c["within_one"] for c in a["columns"]) == a["within_one"]


def printed_format(text):
    """How the report prints a value: ("F", decimals) for "19.40", ("E", mantissa digits) for
    "-0.2154E+00"."""
    mantissa, e, _ = text.upper().partition("E")
    digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
    return ("E" if e else "F", digits)


def as_printed(value, fmt):
    """`value` as the report's format prints it, and the unit of its last digit."""
    kind, digits = fmt
    if kind == "F":
        return round(value, digits), 10.0 ** -digits
    text = f"{value:.{digits - 1}e}"  # 0.2154E+00 is 2.154e-01: the same significant digits
    exponent = int(text.split("e")[1]) + 1
    return float(text), 10.0 ** (exponent - digits)


def test_agreement_of_table_11_recomputed_in_python(sample_result, np):
    # Table 11 (torso linear kinematics, data/reference/a045/torso_linear.csv) compared here from
    # the NumPy channels, independently of the engine's comparison: each of our values as the
    # report's column prints it, against the printed value, in units of its last printed digit.
    slips = {(row["column"], round(float(row["time"]), 4))
             for row in csv.DictReader(open(REFERENCE_DIR / "slips.csv"))
             if row["file"] == "torso_linear.csv"}
    channel = {"x_disp": "torso_x_disp", "x_vel": "torso_x_vel", "x_accel_g": "torso_x_accel",
               "y_disp": "torso_y_disp", "y_vel": "torso_y_vel", "y_accel_g": "torso_y_accel",
               "z_disp": "torso_z_disp", "z_vel": "torso_z_vel", "z_accel_g": "torso_z_accel"}
    rows = list(csv.DictReader(open(REFERENCE_DIR / "torso_linear.csv")))
    # A column's format is that of its values other than zero (a zero prints "0.0" anywhere).
    formats = {}
    for column in channel:
        seen = [printed_format(r[column]) for r in rows
                if r[column].strip() and float(r[column]) != 0.0]
        formats[column] = max(set(seen), key=seen.count)
    t = sample_result.time
    per_column = {}
    for row in rows:
        time = float(row["time"])
        i = int(np.argmin(np.abs(t - time)))
        assert abs(t[i] - time) < 1e-9
        for column, key in channel.items():
            if (column, round(time, 4)) in slips or row[column].strip() == "":
                continue
            printed = float(row[column])
            fmt = formats[column] if printed == 0.0 else printed_format(row[column])
            mine, unit = as_printed(sample_result.channels[key][i], fmt)
            if printed == 0.0:
                unit = min(unit, as_printed(0.0, formats[column])[1])
            within = abs(mine - printed) / unit <= 1.0 + 1e-6
            v, w = per_column.get(column, (0, 0))
            per_column[column] = (v + 1, w + within)
    engine = {c["column"]: c for c in sample_result.agreement(str(REFERENCE_DIR))["columns"]
              if c["table"] == "torso_linear"}
    assert set(engine) == set(per_column)
    for column, (v, w) in per_column.items():
        assert engine[column]["values"] == v, column
        assert engine[column]["within_one"] == w, column
    values = sum(v for v, _ in per_column.values())
    within_one = sum(w for _, w in per_column.values())
    assert values > 300 and within_one / values >= 0.85


def test_arrays_equal_the_csv(sample_result, np, tmp_path):
    written = sample_result.write(str(tmp_path), name="a045")
    assert sorted(p.rsplit("/", 1)[1] for p in written) == ["a045.csv", "a045.json", "a045.txt"]
    with open(tmp_path / "a045.csv") as f:
        assert f.readline().startswith("# hsri3d-results-csv")
        header = next(csv.reader([f.readline()]))
        rows = [[float(x) for x in line.split(",")] for line in f]
    table = np.array(rows)
    assert header[0] == "time [s]"
    info = sample_result.channel_info
    assert header[1:] == [c["column"] for c in info]
    assert np.array_equal(table[:, 0], np.array([float(f"{v:.10g}") for v in sample_result.time]))
    for j, c in enumerate(info, start=1):
        ours = sample_result.channels[c["key"]]
        # The CSV holds every value to 10 significant digits: rounded so, the arrays are equal.
        assert np.array_equal(table[:, j], np.array([float(f"{v:.10g}") for v in ours])), c["key"]
    assert len(info) == len(sample_result.channels) == len(sample_result.units)


def test_files_equal_those_of_the_program(sample_result, hsri3d_program, tmp_path):
    cli = tmp_path / "cli"
    py = tmp_path / "py"
    subprocess.run([hsri3d_program, "run", str(SAMPLE_DECK), "-o", str(cli), "-q",
                    "--date", "FEB 23, 1971"], check=True)
    sample_result.write(str(py))  # the stem of the deck file, as the program names them
    for name in ("a045.txt", "a045.csv"):
        assert (py / name).read_bytes() == (cli / name).read_bytes(), name
    ours = json.loads((py / "a045.json").read_text())
    theirs = json.loads((cli / "a045.json").read_text())
    assert ours == theirs
    assert sample_result.pages == (cli / "a045.txt").read_text()


def test_recording_files(sample_result, tmp_path):
    written = sample_result.write(str(tmp_path), name="rec", recording=3)
    assert (tmp_path / "rec.movie").stat().st_size > 0
    assert (tmp_path / "rec.summary").stat().st_size > 0
    assert len(written) == 5
    assert not list(tmp_path.glob("*.partial"))


def test_injury_and_messages(sample_result):
    injury = sample_result.injury
    assert isinstance(injury, dict) and injury
    again = json.loads(json.dumps(injury))  # plain Python values only
    assert again == injury
    for m in sample_result.messages:
        assert m["kind"] in ("warning", "fatal") and m["text"]
    assert "INJURY" in sample_result.pages


def test_to_pandas(sample_result, np):
    pd = require_module("pandas", "pandas is not installed (python3-pandas)")
    df = sample_result.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert df.shape == (41, len(sample_result.channels))
    assert np.array_equal(df.index.to_numpy(), sample_result.time)
    assert np.array_equal(df["head_x_disp"].to_numpy(), sample_result.channels["head_x_disp"])
    assert df.attrs["units"]["head_x_disp"] == "in" and df.attrs["units"]["time"] == "s"


def test_run_takes_model_scenario_or_path(hsri3d, sample_result, np):
    s = hsri3d.read(str(SAMPLE_DECK))
    for what in (s, s.model(), str(SAMPLE_DECK), SAMPLE_DECK):
        r = hsri3d.run(what)
        assert np.array_equal(r.channels["head_x_disp"], sample_result.channels["head_x_disp"])
    with pytest.raises(TypeError):
        hsri3d.run(42)
    with pytest.raises(IndexError):
        hsri3d.run(s, deck=2)


def test_scenario_runs_like_its_deck(hsri3d, sample_result, np):
    # examples/a045.yaml is the sample deck as a scenario: the same Model, the same run.
    r = hsri3d.run(str(SAMPLE_SCENARIO))
    for key, values in sample_result.channels.items():
        assert np.array_equal(r.channels[key], values), key


def test_run_stopped_by_a_fatal_error(hsri3d, np, tmp_path):
    # The S card's execution time limit (0.1 ms of processor time; the run needs tens of ms)
    # stops the run with Table 19's message: not an exception, a result that says where and why.
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    s.integration.execution_time_limit = "0.1 ms"
    r = hsri3d.run(s)
    assert not r.completed
    assert "RUN TIME LIMIT" in r.stop_reason
    assert r.stop_time < 0.2 and r.time[-1] <= r.stop_time
    assert [m["kind"] for m in r.messages] == ["fatal"]
    assert "RUN STOPPED AT TIME" in r.pages
    assert "stopped" in repr(r)
    r.write(str(tmp_path), name="stopped")
    assert (tmp_path / "stopped.csv").stat().st_size > 0
    summary = json.loads((tmp_path / "stopped.json").read_text())
    assert json.dumps(summary).count("RUN TIME LIMIT") >= 1


def test_steps_are_the_injury_samples(sample_result, np):
    st, units = sample_result.steps, sample_result.step_units
    n = st["time"].shape[0]
    assert n > 400 and np.all(np.diff(st["time"]) > 0)
    assert st["head_acceleration"].shape == (n, 3) and st["belt_force"].shape == (n, 4)
    assert st["chest_force"].shape == (n,)
    assert units["head_acceleration"] == "g" and units["belt_force"] == "lb"
    assert set(units) == set(st)
    # Every print time is an established step: there the step sample's head acceleration (g,
    # inertial) is the printed channel's (Table 21 variable 10, head X-accel).
    i = np.searchsorted(st["time"], sample_result.time)
    assert np.allclose(st["time"][i], sample_result.time, rtol=0, atol=1e-12)
    assert np.allclose(st["head_acceleration"][i, 0], sample_result.channels["head_x_accel"],
                       rtol=1e-12, atol=1e-9)
