#!/usr/bin/env bash
# Installs what hsri3d needs on a fresh Debian machine (Debian's packages only).
#   --tests  also what the tests need (GoogleTest, Google Benchmark, Chromium for the report test,
#            clang with its libFuzzer and sanitizer runtimes for scripts/fuzz.sh, dpkg-dev for the
#            Debian package test, pytest, pandas, matplotlib and jupyter nbconvert for the Python
#            module's tests and its notebook)
set -euo pipefail
packages=(cmake g++ make pkg-config libeigen3-dev libfmt-dev nlohmann-json3-dev libcli11-dev
          libcairo2-dev libgif-dev libzip-dev libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev
          clang-format help2man
          # studies: the results database (SQLite) and MPI (OpenMPI; docs/studies.md)
          libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin
          # the Python module (pybind11, NumPy; docs/python.md)
          python3-dev pybind11-dev python3-pybind11 python3-numpy)
# Node.js and npm (for bundling the report's front end): the machine's own when it has them
# (a Node.js package that bundles npm conflicts with Debian's npm package).
command -v node > /dev/null || packages+=(nodejs)
command -v npm > /dev/null || packages+=(npm)
if [[ "${1:-}" == "--tests" ]]; then
  packages+=(chromium clang libclang-rt-dev dpkg-dev
             python3-pytest python3-pandas python3-matplotlib jupyter-nbconvert python3-ipykernel
             python3-nbformat)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
