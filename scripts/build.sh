#!/usr/bin/env bash
# Builds hsri3d into build/ (and the report's front end into web/dist from npm).
#   build.sh [build-dir] [extra cmake arguments...]
# HSRI3D_BUILD_TARGETS="t1 t2" builds only those targets (scripts/run-sample.sh: hsri3d alone);
# unset, everything (program, man pages, tests, benchmarks).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dir="${1:-$root/build}"
shift || true
if [[ -f "$root/web/package.json" ]]; then
  (cd "$root/web" && { [[ -d node_modules ]] || npm ci --no-audit --no-fund --loglevel=error; } && npm run --silent build)
fi
# The JSON Schema validator of the scenario tests (ajv), from tests/scenario/schema/package-lock.json.
if [[ -f "$root/tests/scenario/schema/package.json" ]]; then
  (cd "$root/tests/scenario/schema" && { [[ -d node_modules ]] || npm ci --no-audit --no-fund --loglevel=error; })
fi
# Optimized without debug information by default (faster to build); arguments after the build
# folder override (e.g. -DCMAKE_BUILD_TYPE=RelWithDebInfo).
# ccache, when the machine has it, makes rebuilds of unchanged files free.
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Paths inside the checkout are hashed relative to it, so clones in other folders share hits.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
cmake -S "$root" -B "$dir" -G "Unix Makefiles" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" "$@" > "$dir.configure.log" 2>&1 \
  || { cat "$dir.configure.log"; exit 1; }
targets=()
for t in ${HSRI3D_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
