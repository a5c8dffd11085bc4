"""Shared fixtures of the Python module's tests (tests/python, docs/python.md).

A prerequisite that is missing (the module itself, NumPy, pandas, jupyter nbconvert, the hsri3d
program) skips the tests that need it on a developer's machine, but fails them when the
environment variable CI is set, as tests/prerequisite.h does for the C++ tests: the README's
test command on a fresh machine installs all of them.
"""

import importlib
import os
import pathlib
import shutil

import pytest

SOURCE_DIR = pathlib.Path(
    os.environ.get("HSRI3D_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SAMPLE_DECK = SOURCE_DIR / "examples" / "a045.deck"
SAMPLE_SCENARIO = SOURCE_DIR / "examples" / "a045.yaml"
REFERENCE_DIR = SOURCE_DIR / "data" / "reference" / "a045"


def in_ci():
    ci = os.environ.get("CI", "")
    return ci not in ("", "0", "false")


def require(condition, why):
    """Skips the calling test (fails it when CI is set) unless `condition` holds."""
    if not condition:
        if in_ci():
            pytest.fail(f"{why} (CI is set: this test may not skip)")
        pytest.skip(why)


def require_module(name, why=None):
    try:
        return importlib.import_module(name)
    except ImportError:
        require(False, why or f"the Python module {name} is not installed")


def script_env(**extra):
    """The environment of a Python script run in a folder of its own: the module's folder (of
    PYTHONPATH) as an absolute path, and `extra`."""
    e = dict(os.environ)
    e["PYTHONPATH"] = os.pathsep.join(
        os.path.abspath(p) for p in e.get("PYTHONPATH", "").split(os.pathsep) if p)
    e.update(extra)
    return e


@pytest.fixture(scope="session")
def hsri3d():
    return require_module(
        "hsri3d", "the hsri3d module is not built (PYTHONPATH=build/python after the build)")


@pytest.fixture(scope="session")
def np():
    return require_module("numpy", "NumPy is not installed (python3-numpy)")


@pytest.fixture(scope="session")
def hsri3d_program():
    path = os.environ.get("HSRI3D_BINARY") or shutil.which("hsri3d")
    require(path and os.path.exists(path), "the hsri3d program is not built")
    return path


@pytest.fixture(scope="session")
def sample_result(hsri3d):
    """The sample deck run once to T_max (the tests only read it)."""
    return hsri3d.run(hsri3d.read(str(SAMPLE_DECK)), date="FEB 23, 1971")
