#!/bin/sh
# Stands for a Python test when the build has no Python module (HSRI3D_PYTHON off: Python's
# development files or pybind11 not found): skips (77) on a developer's machine, fails when CI
# is set, as every test with a missing prerequisite does (tests/prerequisite.h).
echo "the Python module hsri3d is not built (needs python3-dev and pybind11-dev)" >&2
case "${CI:-}" in
  "" | 0 | false) exit 77 ;;
  *) exit 1 ;;
esac
