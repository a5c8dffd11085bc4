#!/usr/bin/env bash
# Set up, build and pass the tests: the normal build, an ASan+UBSan build of the same tests, and
# every reader fuzzed for 30 s (scripts/fuzz.sh, docs/reliability.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-dependencies.sh" --tests
"$root/scripts/check-format.sh"
jobs="$(nproc)"
phase() { echo "== $1 (${SECONDS} s since the start)"; }
phase "normal build"
# Everything, whatever options the folder was configured with before.
"$root/scripts/build.sh" "$root/build" -DHSRI3D_TESTS=ON -DHSRI3D_BENCH=ON
phase "normal tests"
ctest --test-dir "$root/build" --output-on-failure -j"$jobs"
phase "sanitizer build"
# The sanitizer build: unoptimized, without debug information to save build time (reports then
# name functions, not lines; rebuild with -g to get lines). Three tests run in the normal build
# only, because unoptimized under the sanitizers each alone takes minutes and what they test is
# file and process handling, not memory: the kill-safety test (fifty decks killed ten times),
# the study's kill -9 and Ctrl-C resumption (Resume.*), and the run of the report-limits deck
# converted both ways (2 s of 250 pairs, three times; the deck itself runs under the sanitizers
# in ReportLimits.*).
"$root/scripts/build.sh" "$root/build-sanitize" -DHSRI3D_SANITIZE=ON -DHSRI3D_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions="$root/tests/lsan.supp" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-sanitize" --output-on-failure -j"$jobs" \
  -E '^KillSafety\.|^Resume\.|EveryDeckRun.*report_limits'
phase "fuzzing (30 s per target)"
"$root/scripts/fuzz.sh" 30
phase "done"
