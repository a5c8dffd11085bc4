"""The example script of docs/python.md and the notebook of examples/ run as a user runs them, so
that they cannot rot."""

import re
import subprocess
import sys

from conftest import SOURCE_DIR, require_module, script_env


def env():
    return script_env(HSRI3D_SOURCE_DIR=str(SOURCE_DIR), MPLBACKEND="Agg")


def run_script_of_section(title, folder):
    """Runs the first Python block of the section `title` of docs/python.md in `folder`."""
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    section = text.split(title, 1)[1]
    script = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    done = subprocess.run([sys.executable, "-c", script], cwd=folder, env=env(),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done


def test_sweep_script_of_the_docs(hsri3d, tmp_path):
    require_module("matplotlib", "matplotlib is not installed (python3-matplotlib)")
    done = run_script_of_section("## A sweep, plotted", tmp_path)
    assert (tmp_path / "belt_slack_sweep.png").stat().st_size > 1000
    peaks = [float(x) for x in re.findall(r"head x up to ([-0-9.]+) in", done.stdout)]
    assert len(peaks) == 5
    # More slack in the shoulder belts, the head goes further forward.
    assert all(b > a for a, b in zip(peaks, peaks[1:])), peaks


def test_notebook_executes(hsri3d, tmp_path):
    require_module("matplotlib", "matplotlib is not installed (python3-matplotlib)")
    require_module("nbconvert", "jupyter nbconvert is not installed (jupyter-nbconvert)")
    require_module("ipykernel", "the Python kernel is not installed (python3-ipykernel)")
    notebook = SOURCE_DIR / "examples" / "python_sweep.ipynb"
    done = subprocess.run(
        [sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
         "--ExecutePreprocessor.timeout=300", "--output-dir", str(tmp_path), str(notebook)],
        env=env(), capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    executed = (tmp_path / "python_sweep.ipynb").read_text()
    assert "4140 printed values" in executed
    assert '"output_type": "error"' not in executed


def test_study_script_of_the_docs(hsri3d, tmp_path):
    require_module("pandas", "pandas is not installed (python3-pandas)")
    done = run_script_of_section("## Studies", tmp_path)
    # The database and the study file beside it, as the page says.
    for name in ("cushion.sqlite", "cushion.study.yaml", "cushion.base.yaml"):
        assert (tmp_path / name).exists(), name
    lines = done.stdout.split("\n")
    assert lines[0].split() == ["cushion_k1", "belt_slack", "hic15"]
    rows = [[float(x) for x in line.split()] for line in lines[1:] if line.strip()]
    assert 4 <= len(rows) <= 6  # the runs not stopped by a fatal error
    assert all(200 <= k <= 300 and 0.2 <= b <= 0.8 and h > 100 for k, b, h in rows)
