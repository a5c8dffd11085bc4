#!/usr/bin/env bash
# ctest install_prefix (docs/install.md): installs the build into a temporary prefix and uses it
# as a user would, from a temporary folder, with nothing of the source tree copied:
#   - the installed program runs the installed sample deck and writes its outputs;
#   - its report embeds the installed front-end bundle (a marker appended to the installed copy
#     shows up in the page), and with that copy gone it fails naming it instead of falling back
#     to the source tree's web/dist;
#   - every subcommand `hsri3d --help` lists has its man page;
#   - a ten-line C++ program (tests/install/consumer) builds against the installed package with
#     find_package(hsri3d), reads the deck, runs it and gets the report's peak lap belt load.
#   install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
consumer_src="$(cd "$2" && pwd)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/hsri3d-install-test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" || {
  cat "$tmp/install.log"
  fail "cmake --install"
}
hsri3d="$prefix/bin/hsri3d"
share="$prefix/share/hsri3d"
for f in "$hsri3d" "$share/report.bundle.js" "$share/examples/a045.deck" \
  "$share/reference/a045/belt_loads.csv" "$prefix/lib/cmake/hsri3d/hsri3dConfig.cmake" \
  "$prefix/lib/cmake/hsri3d/hsri3dConfigVersion.cmake" "$prefix/include/hsri3d/deck/deck.h" \
  "$prefix/lib/libhsri3d_simulation.a"; do
  [[ -s "$f" ]] || fail "not installed: $f"
done

# Everything below runs in an empty folder outside the source and build trees.
work="$tmp/work"
mkdir -p "$work"
cd "$work"
unset HSRI3D_WEB_BUNDLE

# The sample deck: 41 print points to 0.2 s (the report's Tables 10-15).
"$hsri3d" run "$share/examples/a045.deck" --output out --recording 3 --date "FEB 23, 1971" \
  > run.out || fail "hsri3d run of the installed sample deck"
grep -q "^a045: 41 print points to t = 0.2 s" run.out || fail "run summary: $(cat run.out)"
for f in a045.txt a045.csv a045.json a045.movie a045.summary; do
  [[ -s "out/$f" ]] || fail "hsri3d run wrote no out/$f"
done

# The report embeds the installed bundle: mark the installed copy and find the mark in the page.
marker="/* hsri3d install test $$-$RANDOM */"
printf '\n%s\n' "$marker" >> "$share/report.bundle.js"
"$hsri3d" report "$share/examples/a045.deck" -o a045.html \
  --reference "$share/reference/a045" > report.out || fail "hsri3d report from the installation"
grep -qF "$marker" a045.html || fail "a045.html does not embed $share/report.bundle.js"
[[ $(stat -c %s a045.html) -gt $(stat -c %s "$share/report.bundle.js") ]] ||
  fail "a045.html is smaller than the bundle it embeds"
# Without the installed copy the program names it and never reads the source tree's web/dist.
mv "$share/report.bundle.js" "$tmp/bundle.js"
set +e
"$hsri3d" report "$share/examples/a045.deck" -o missing.html > /dev/null 2> missing.err
code=$?
set -e
mv "$tmp/bundle.js" "$share/report.bundle.js"
if [[ -f /usr/local/share/hsri3d/report.bundle.js ]]; then
  echo "note: /usr/local has an installed hsri3d bundle; the missing-bundle case is not checked"
else
  [[ $code -eq 2 ]] || fail "report without its bundle: exit code $code, expected 2"
  grep -qF "$share/report.bundle.js" missing.err || fail "not named: $(cat missing.err)"
  if grep -q "web/dist" missing.err; then fail "looked in the source tree: $(cat missing.err)"; fi
  [[ ! -e missing.html ]] || fail "a report was written without the bundle"
fi

# A man page for the program and for each subcommand its --help lists.
man1="$prefix/share/man/man1"
subcommands=$("$hsri3d" --help | sed -n '/^Subcommands:/I,$p' | awk 'NR > 1 && /^  [a-z]/ {print $1}')
[[ -n "$subcommands" ]] || fail "hsri3d --help lists no subcommands"
grep -q '^\.TH HSRI3D ' "$man1/hsri3d.1" || fail "no man page hsri3d.1"
for s in $subcommands; do
  page="$man1/hsri3d-$s.1"
  [[ -s "$page" ]] || fail "no man page for hsri3d $s: $page"
  grep -q "^\.TH \"\?HSRI3D-${s^^}\"\? " "$page" || fail "$page: no .TH line for hsri3d-$s"
  grep -q "^hsri3d-$s \\\\- ." "$page" || fail "$page: NAME line without a description"
  grep -qF -- '\-\-help' "$page" || fail "$page: the options of hsri3d $s are missing"
done

# A program of one's own, against the installed package only.
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$consumer_src" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  > "$tmp/consumer.log" 2>&1 || {
  cat "$tmp/consumer.log"
  fail "configuring a program with find_package(hsri3d)"
}
grep -q "^hsri3d_DIR:PATH=$prefix/lib/cmake/hsri3d$" "$tmp/consumer/CMakeCache.txt" ||
  fail "find_package(hsri3d) found another hsri3d: $(grep hsri3d_DIR "$tmp/consumer/CMakeCache.txt")"
cmake --build "$tmp/consumer" -j2 > "$tmp/consumer-build.log" 2>&1 || {
  cat "$tmp/consumer-build.log"
  fail "building a program against the installed engine"
}
includes=$(grep "^CXX_INCLUDES" "$tmp/consumer/CMakeFiles/peak_lap_belt.dir/flags.make")
source_root="$(cd "$consumer_src/../../.." && pwd)"
[[ "$includes" == *"$prefix/include"* && "$includes" != *"$source_root/engine"* &&
  "$includes" != *"$build"* ]] || fail "the program was not compiled against $prefix: $includes"
read -r status points peak < <("$tmp/consumer/peak_lap_belt" "$share/examples/a045.deck")
[[ "$status" == completed && "$points" == 41 ]] || fail "consumer: $status $points $peak"
# The report's Table 12 prints 2594.8 lb at 0.065 s for the sum of the seat belts; within 0.5 %.
awk -v p="$peak" 'BEGIN { exit !(p > 2594.8 * 0.995 && p < 2594.8 * 1.005) }' ||
  fail "consumer: peak lap belt load $peak lb, the report's Table 12 has 2594.8 lb"
echo "installed into $prefix: run, report, $(echo "$subcommands" | wc -w) subcommand man pages," \
  "and a program of one's own (peak lap belt load $peak lb) all work"
