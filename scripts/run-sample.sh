#!/usr/bin/env bash
# The main job: set up, build, and run the report's sample deck (examples/a045.deck).
# Outputs go to out/a045/: the printed pages (a045.txt), time histories (a045.csv), summary
# (a045.json), movie and summary files (a045.movie, a045.summary), the HTML report (a045.html),
# plots (plots/) and stick-figure frames with an animation (frames/, a045.gif).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-dependencies.sh"
# Only the program: a first run does not wait for the tests, benchmarks and man pages, which
# scripts/test.sh builds in the same folder with the same settings (docs/install.md).
HSRI3D_BUILD_TARGETS=hsri3d "$root/scripts/build.sh" "$root/build"
out="$root/out/a045"
mkdir -p "$out"
hsri3d="$root/build/hsri3d"
deck="$root/examples/a045.deck"
reference="$root/data/reference/a045"
"$hsri3d" run "$deck" --output "$out" --recording 3 "$@"
ref_args=()
[[ -d "$reference" ]] && ref_args=(--reference "$reference")
"$hsri3d" report "$deck" -o "$out/a045.html" --plots "$out/plots" "${ref_args[@]}"
"$hsri3d" picture "$out/a045.movie" --png "$out/frames" --gif "$out/a045.gif"
echo "outputs in $out:"
ls -1 "$out"
