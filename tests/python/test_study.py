"""Studies from Python: a small Latin hypercube of the sample scenario from a study file and from
a dict, the table against `hsri3d study export`, resuming, the errors of a bad parameter path as
the command line says them, and one run of the study against hsri3d.run of the same change."""

import csv
import math
import signal
import subprocess
import sys
import time

import pytest

from conftest import SAMPLE_SCENARIO, require_module, script_env

# 6 runs of the sample scenario: the seat cushion's stiffness and both shoulder belts' slack.
# Run 5 stops on the integrator's fatal error (Table 19): a stopped run is in the table too.
STUDY_TEXT = f"""hsri3d_study: 1
name: cushion and slack
base: {SAMPLE_SCENARIO}
parameters:
  cushion_k1:
    path: contacts.seat_cushion.k1
    unit: lb/in
    range: [200, 300]
  belt_slack:
    paths: [belts.left_shoulder.slack, belts.right_shoulder.slack]
    unit: in
    range: [0.2, 0.8]
design:
  type: latin_hypercube
  runs: 6
  seed: 7
responses:
  hic15: {{criterion: HIC15}}
  head_forward: {{channel: head_x_disp, of: max}}
"""

STUDY_DICT = {
    "name": "cushion and slack",
    "parameters": {
        "cushion_k1": {"path": "contacts.seat_cushion.k1", "unit": "lb/in", "range": [200, 300]},
        "belt_slack": {"paths": ["belts.left_shoulder.slack", "belts.right_shoulder.slack"],
                       "unit": "in", "range": [0.2, 0.8]},
    },
    "design": {"type": "latin_hypercube", "runs": 6, "seed": 7},
    "responses": {"hic15": {"criterion": "HIC15"},
                  "head_forward": {"channel": "head_x_disp", "of": "max"}},
}

COLUMNS = ("run", "status", "cushion_k1", "belt_slack", "hic15", "head_forward", "message",
           "wall_time")


@pytest.fixture(scope="module")
def file_study(hsri3d, np, tmp_path_factory):
    folder = tmp_path_factory.mktemp("study")
    (folder / "s.yaml").write_text(STUDY_TEXT)
    return hsri3d.study(str(folder / "s.yaml"), jobs=2)


@pytest.fixture(scope="module")
def dict_study(hsri3d, np, tmp_path_factory):
    folder = tmp_path_factory.mktemp("dict")
    study = dict(STUDY_DICT, base=hsri3d.read(str(SAMPLE_SCENARIO)))
    return hsri3d.study(study, db=folder / "d.sqlite", jobs=2)


def test_file_study_table(file_study, np):
    t = file_study
    assert t.path.endswith("s.sqlite")  # beside the study file, as `hsri3d study run` names it
    assert len(t) == 6 and t.runs_total == 6 and t.design == "latin_hypercube"
    assert t.parameters == ["cushion_k1", "belt_slack"]
    assert t.responses == ["hic15", "head_forward"]
    assert t.units["cushion_k1"] == "lb/in" and t.units["head_forward"] == "in"
    assert t.summary["before"] == 0
    assert t.summary["done"] + t.summary["stopped"] + t.summary["failed"] == 6
    a = t.to_numpy()
    assert a.dtype.names == COLUMNS
    assert list(a["run"]) == [1, 2, 3, 4, 5, 6]
    # Latin hypercube: one run in each sixth of every parameter's range.
    assert sorted(int((v - 200) // (100 / 6)) for v in a["cushion_k1"]) == list(range(6))
    assert sorted(int((v - 0.2) // (0.6 / 6)) for v in a["belt_slack"]) == list(range(6))
    done = a["status"] == "done"
    assert done.sum() == t.summary["done"] >= 4
    assert np.all(np.isfinite(a["hic15"][done])) and np.all(a["hic15"][done] > 100)
    # The sample run's head goes forward some 25 in (the report's Table 13).
    assert np.all((a["head_forward"][done] > 20) & (a["head_forward"][done] < 35))
    stopped = a["status"] == "stopped"
    assert all("FATAL ERROR" in m for m in a["message"][stopped])
    assert np.all(np.isnan(a["hic15"][stopped]))


def test_shard(hsri3d, file_study, np):
    # Shard 2 of 2: the runs 4 to 6, in a database named as `hsri3d study run --shard 2/2`
    # names it, with the values of the whole study's runs.
    t = hsri3d.study(file_study.study_file, shard=(2, 2))
    assert t.path.endswith("s-2of2.sqlite") and t.runs_total == 6
    a, whole = t.to_numpy(), file_study.to_numpy()
    assert list(a["run"]) == [4, 5, 6]
    assert np.array_equal(a["hic15"], whole["hic15"][3:], equal_nan=True)
    assert hsri3d.study(file_study.study_file, shard="2/2").summary["before"] == 3


def test_dict_study_equals_file_study(file_study, dict_study, np):
    a, b = file_study.to_numpy(), dict_study.to_numpy()
    assert dict_study.path.endswith("d.sqlite") and dict_study.name == "cushion and slack"
    for name in COLUMNS[:6]:  # the same design, the same runs: the same values bit for bit
        assert np.array_equal(a[name], b[name], equal_nan=name not in ("run", "status")), name
    assert list(a["message"]) == list(b["message"])


def read_export(program, db, out):
    subprocess.run([program, "study", "export", str(db), "-o", str(out)], check=True)
    with open(out, newline="") as f:
        return list(csv.reader(f))


def test_table_equals_the_export(file_study, hsri3d_program, tmp_path):
    rows = read_export(hsri3d_program, file_study.path, tmp_path / "t.csv")
    assert rows[0] == ["run", "status", "cushion_k1 [lb/in]", "belt_slack [in]",
                       "hic15 [G**2.5 SEC]", "head_forward [in]", "message", "wall_time [s]"]
    a = file_study.to_numpy()
    assert len(rows) - 1 == len(a)
    for cells, rec in zip(rows[1:], a):
        assert int(cells[0]) == rec["run"] and cells[1] == rec["status"]
        for text, name in zip(cells[2:6], COLUMNS[2:6]):
            # The CSV writes the shortest text that reads back as the same double.
            assert (float(text) == rec[name]) if text else math.isnan(rec[name]), (cells, name)
        assert cells[6] == rec["message"]
        assert float(cells[7]) == pytest.approx(rec["wall_time"], abs=5e-7)


def test_pandas(file_study):
    require_module("pandas", "pandas is not installed (python3-pandas)")
    df = file_study.to_pandas()
    assert list(df.columns) == list(COLUMNS)
    assert df["cushion_k1"].tolist() == file_study.to_numpy()["cushion_k1"].tolist()


def test_resumed_and_read_again(hsri3d, dict_study, hsri3d_program, np):
    # The same study again: every run is in the database, none is run again.
    again = hsri3d.study(dict(STUDY_DICT, base=hsri3d.read(str(SAMPLE_SCENARIO))),
                         db=dict_study.path)
    assert again.summary["before"] == 6 and again.summary["done"] == 0
    opened = hsri3d.open_study(dict_study.path)
    assert opened.summary is None
    assert np.array_equal(opened.to_numpy()["hic15"], dict_study.to_numpy()["hic15"],
                          equal_nan=True)
    # The command line reads the same database, and runs the study file written beside it.
    status = subprocess.run([hsri3d_program, "study", "status", dict_study.path],
                            capture_output=True, text=True, check=True).stdout
    assert "cushion and slack" in status and "6 in this database" in status
    assert dict_study.study_file.endswith("d.study.yaml")
    assert dict_study.base_file.endswith("d.base.yaml")
    subprocess.run([hsri3d_program, "study", "run", dict_study.study_file, "--db",
                    dict_study.path], check=True, capture_output=True)


def test_bad_parameter_path(hsri3d, hsri3d_program, tmp_path):
    study = tmp_path / "bad.yaml"
    study.write_text(STUDY_TEXT.replace("seat_cushion.k1", "seat_cushion.k9"))
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.study(str(study))
    e = caught.value
    assert e.file == str(study) and e.line == 5 and e.key == "parameters.cushion_k1"
    assert "contacts.seat_cushion.k9" in e.message
    # The command line's message, word for word, with its exit code for bad input.
    cli = subprocess.run([hsri3d_program, "study", "run", str(study)], capture_output=True,
                         text=True)
    assert cli.returncode == 2 and str(e) in cli.stderr
    assert not (tmp_path / "bad.sqlite").exists()
    # A dict says the same of the line of its written study file.
    bad = dict(STUDY_DICT, base=str(SAMPLE_SCENARIO))
    bad["parameters"] = {"cushion_k1": {"path": "contacts.seat_cushion.k9", "range": [1, 2]}}
    with pytest.raises(hsri3d.Error) as caught:
        hsri3d.study(bad, db=tmp_path / "d.sqlite")
    e = caught.value
    assert e.file.endswith("d.study.yaml") and e.key == "parameters.cushion_k1"
    assert e.line == open(e.file).read().splitlines().index("  cushion_k1:") + 1


def test_dict_of_numpy_numbers(hsri3d, np, dict_study, tmp_path):
    # Values computed with NumPy (arrays, np.int64, np.float64) are written as the numbers they
    # are: np.float32(0.2) as the float 0.2 stands for (0.20000000298023224), not as 0.2.
    study = dict(STUDY_DICT, base=str(SAMPLE_SCENARIO))
    study["design"] = {"type": "latin_hypercube", "runs": np.int64(6), "seed": np.int64(7)}
    study["parameters"] = dict(study["parameters"])
    study["parameters"]["cushion_k1"] = dict(study["parameters"]["cushion_k1"],
                                             range=np.array([200.0, 300.0]))
    study["parameters"]["belt_slack"] = dict(study["parameters"]["belt_slack"],
                                             range=[np.float32(0.2), np.float64(0.8)])
    t = hsri3d.study(study, db=tmp_path / "n.sqlite")
    assert "runs: 6\n  seed: 7\n" in open(t.study_file).read()
    text = open(t.study_file).read()
    assert "range: [200.0, 300.0]" in text and "range: [0.20000000298023224, 0.8]" in text
    assert np.array_equal(t.to_numpy()["cushion_k1"], dict_study.to_numpy()["cushion_k1"])


def test_another_study_over_a_database(hsri3d, dict_study):
    # Another dict with the same db: an error, and the files the database names stay as they were.
    before = {f: open(f).read() for f in (dict_study.study_file, dict_study.base_file)}
    other = hsri3d.read(str(SAMPLE_SCENARIO))
    other.belts["left_shoulder"].slack = 1.0
    with pytest.raises(hsri3d.Error, match="another study"):
        hsri3d.study(dict(STUDY_DICT, base=other), db=dict_study.path)
    changed = dict(STUDY_DICT, base=str(SAMPLE_SCENARIO), name="another")
    with pytest.raises(hsri3d.Error, match="another study"):
        hsri3d.study(changed, db=dict_study.path)
    assert {f: open(f).read() for f in before} == before


def test_dict_errors(hsri3d, tmp_path):
    with pytest.raises(ValueError, match="db="):
        hsri3d.study(dict(STUDY_DICT, base=str(SAMPLE_SCENARIO)))
    with pytest.raises(TypeError, match="base"):
        hsri3d.study(dict(STUDY_DICT, base=3), db=tmp_path / "x.sqlite")
    with pytest.raises(ValueError, match="K/N"):
        hsri3d.study(dict(STUDY_DICT, base=str(SAMPLE_SCENARIO)), db=tmp_path / "x.sqlite",
                     shard="3/2")
    with pytest.raises(hsri3d.Error) as caught:  # the reader's own check of a key
        hsri3d.study(dict(STUDY_DICT, base=str(SAMPLE_SCENARIO), desing={}),
                     db=tmp_path / "x.sqlite")
    assert caught.value.key is not None and "desing" in str(caught.value)


def test_a_run_equals_hsri3d_run(hsri3d, file_study):
    # The study's run 1 is the base with its values set by the key paths: hsri3d.run of that
    # changed scenario gives the same responses (the same engine, the same Model).
    rec = file_study.to_numpy()[0]
    assert rec["status"] == "done"
    s = hsri3d.read(str(SAMPLE_SCENARIO))
    s.set("contacts.seat_cushion.k1", float(rec["cushion_k1"]))
    s.set("belts.left_shoulder.slack", float(rec["belt_slack"]))
    s.set("belts.right_shoulder.slack", float(rec["belt_slack"]))
    r = hsri3d.run(s)
    assert r.completed
    assert r.channels["head_x_disp"].max() == pytest.approx(rec["head_forward"], rel=1e-12)
    hic = [c for c in r.injury["modern"] if c["name"] == "HIC15"]
    assert len(hic) == 1
    assert hic[0]["value"] == pytest.approx(rec["hic15"], rel=1e-12)



INTERRUPTED = """
import sys, hsri3d
print("start", flush=True)
try:
    hsri3d.study(STUDY, db=sys.argv[1], jobs=1)
except KeyboardInterrupt as e:
    print("interrupted:", e, flush=True)
"""


def recorded_runs(hsri3d, db):
    try:
        return int((hsri3d.open_study(db).to_numpy()["status"] != "pending").sum())
    except hsri3d.Error:  # not made yet
        return 0


def test_ctrl_c_stops_the_study_cleanly(hsri3d, tmp_path):
    # SIGINT while the study runs (the GIL released): the runs in flight are recorded, no new
    # one is started, KeyboardInterrupt is raised; the database is whole and the same call goes
    # on. The signal is sent once the first runs are recorded: 300 runs of some 0.02 s each on
    # one thread last seconds longer.
    study = dict(STUDY_DICT, base=str(SAMPLE_SCENARIO))
    study["design"] = {"type": "latin_hypercube", "runs": 300, "seed": 7}
    db = tmp_path / "i.sqlite"
    child = subprocess.Popen([sys.executable, "-c", f"STUDY = {study!r}\n" + INTERRUPTED,
                              str(db)], stdout=subprocess.PIPE, text=True, env=script_env())
    assert child.stdout.readline() == "start\n"
    waited = 0.0
    while recorded_runs(hsri3d, db) == 0 and child.poll() is None and waited < 60:
        time.sleep(0.05)
        waited += 0.05
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert child.returncode == 0, out
    assert out == f"interrupted: {db}: interrupted; the same call goes on where the study stopped\n"
    recorded = recorded_runs(hsri3d, db)
    assert 0 < recorded < 300
    t = hsri3d.study(study, db=db, jobs=2)
    assert t.summary["before"] == recorded
    assert t.summary["done"] + t.summary["stopped"] + t.summary["failed"] == 300 - recorded
    assert recorded_runs(hsri3d, db) == 300
