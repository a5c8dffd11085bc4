#!/usr/bin/env bash
# Instruction counts (valgrind's callgrind) of the sample run, the figures the speed work is
# judged by on a shared machine where times vary (docs/performance.md):
#   evaluate              instructions inside ThreeSegmentOccupant::evaluate (divide by the
#                         run's evaluations, 1163 for the sample deck, for one right-hand side)
#   simulate              instructions inside hsri3d::simulate
#   per deck              instructions of the whole `hsri3d run` of the sample deck
# Usage: scripts/count-instructions.sh [BUILD_DIR] [DECK]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
deck="${2:-$root/examples/a045.deck}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
count() {  # $1: toggle-collect pattern or empty
  local args=()
  [ -n "$1" ] && args=(--toggle-collect="$1")
  valgrind --tool=callgrind "${args[@]}" --callgrind-out-file="$out/cg" \
    "$build/hsri3d" run "$deck" -o "$out/run" --date 1971-06-01 >/dev/null 2>"$out/log"
  grep -E "Collected" "$out/log" | awk '{print $4}'
}
rhs="$(count 'hsri3d::ThreeSegmentOccupant::evaluate*')"
sim="$(count 'hsri3d::simulate*')"
all="$(count '')"
echo "instructions: evaluate (all calls) $rhs; simulate $sim; hsri3d run $all"
