#!/usr/bin/env bash
# Fuzzes every reader of hsri3d with libFuzzer (docs/reliability.md): builds the targets of fuzz/
# with clang into build-fuzz/ (HSRI3D_FUZZ), seeds each from the repository's examples and
# fixtures, runs each for a fixed time, two at a time, and fails when any target found a crash.
#   fuzz.sh [seconds per target, default 30] [target...]
# Environment: HSRI3D_FUZZ_DIR (build folder, default build-fuzz), HSRI3D_FUZZ_JOBS (targets at
# once, default 2), HSRI3D_FUZZ_OUT (where corpora, logs and crashing inputs go, default
# <build folder>/fuzz-runs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-30}"
shift || true
dir="${HSRI3D_FUZZ_DIR:-$root/build-fuzz}"
jobs="${HSRI3D_FUZZ_JOBS:-2}"
out="${HSRI3D_FUZZ_OUT:-$dir/fuzz-runs}"

# target -> its seed files (globs relative to the repository), from examples/ and tests/fixtures/
declare -A seeds=(
  [deck_cards]="examples/*.deck tests/fixtures/decks/*.deck tests/fixtures/fuzz/deck/*"
  [deck_compile]="examples/*.deck tests/fixtures/decks/*.deck tests/fixtures/fuzz/deck/*"
  [deck_run]="examples/*.deck tests/fixtures/decks/*.deck tests/fixtures/fuzz/deck/*"
  [results_csv]="tests/fixtures/results/*.csv"
  [results_json]="tests/fixtures/fuzz/results_json/*"
  [summary_file]="tests/fixtures/results/*.summary tests/fixtures/fuzz/summary_file/*"
  [movie_file]="tests/fixtures/results/*.movie"
  [peek_file]="tests/fixtures/pictures/*.peek"
  [boundary_file]="tests/fixtures/pictures/*.bounds"
  [talk3]="tests/fixtures/talk3/*.txt tests/fixtures/fuzz/talk3/*"
  [scenario]="examples/*.yaml tests/fixtures/scenarios/*.yaml"
  [study_file]="examples/*_study.yaml tests/fixtures/fuzz/study/*"
)
targets=("$@")
((${#targets[@]})) || targets=(deck_cards deck_compile deck_run results_csv results_json
                                summary_file movie_file peek_file boundary_file talk3 scenario
                                study_file)

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Paths inside the checkout are hashed relative to it, so clones in other folders share hits.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
cmake -S "$root" -B "$dir" -G "Unix Makefiles" -DCMAKE_CXX_COMPILER=clang++ -DHSRI3D_FUZZ=ON \
  -DHSRI3D_TESTS=OFF -DHSRI3D_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" "${launcher[@]}" \
  > "$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
cmake --build "$dir" -j"$(nproc)" --target hsri3d_fuzz_all

mkdir -p "$out"
run_target() {
  local t="$1" corpus="$out/$1/corpus" seed_dir="$out/$1/seeds"
  rm -rf "$seed_dir" && mkdir -p "$corpus" "$seed_dir" "$out/$t/crashes"
  local pattern f
  for pattern in ${seeds[$t]}; do
    for f in "$root"/$pattern; do [[ -f "$f" ]] && cp "$f" "$seed_dir/"; done
  done
  # -timeout: one input running longer is a hang; -rss_limit_mb: a memory blow-up is a finding.
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$dir/fuzz/hsri3d_fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$out/$t/crashes/" \
    "$corpus" "$seed_dir" > "$out/$t/log.txt" 2>&1
}
# The figures of a run from libFuzzer's log: executions, and the last status line's coverage
# (cov: edges reached) and features (ft:) and corpus size.
figures() {
  local runs last
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$1" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$1" | grep -o 'cov: [0-9]* ft: [0-9]* corp: [0-9]*' | tail -1)
  echo "$runs executions in ${seconds} s, ${last:-no status line}"
}
status=0
running=0
for t in "${targets[@]}"; do
  [[ -n "${seeds[$t]:-}" ]] || { echo "fuzz.sh: no target '$t'" >&2; exit 2; }
  ( run_target "$t" && echo "fuzz: $t: ok, $(figures "$out/$t/log.txt")" \
      || { echo "fuzz: $t: FAILED - inputs in $out/$t/crashes/, log $out/$t/log.txt"; \
           grep -m5 -E "ERROR|finding|SUMMARY" "$out/$t/log.txt" || true; exit 1; } ) &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || status=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
