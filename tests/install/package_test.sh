#!/usr/bin/env bash
# ctest debian_package (docs/install.md): `cpack -G DEB` makes the packages hsri3d and hsri3d-dev;
# their Depends name what the program links (from dpkg-shlibdeps) and what it opens at first
# use (optional/), and the -dev packages the engine's headers need; their contents are where
# Debian expects them; the program unpacked from the package checks the sample deck and writes a
# report with the packaged bundle.
#   package_test.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/hsri3d-package-test.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
command -v dpkg-deb > /dev/null || fail "dpkg-deb is missing (Debian package dpkg)"

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/packages" > "$tmp/cpack.log" 2>&1 || {
  cat "$tmp/cpack.log"
  fail "cpack -G DEB"
}
version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
arch=$(dpkg --print-architecture)
runtime="$tmp/packages/hsri3d_${version}_${arch}.deb"
dev="$tmp/packages/hsri3d-dev_${version}_${arch}.deb"
[[ -f "$runtime" && -f "$dev" ]] || fail "packages: $(ls "$tmp/packages")"

field() { dpkg-deb --field "$1" "$2"; }
depends=$(field "$runtime" Depends)
for lib in libcairo2 libgif7 libzip4 libfmt libstdc++6 libc6; do
  [[ "$depends" == *"$lib"* ]] || fail "hsri3d Depends lacks $lib: $depends"
done
dev_depends=$(field "$dev" Depends)
for pkg in "hsri3d (= $version)" libeigen3-dev libfmt-dev nlohmann-json3-dev libcairo2-dev \
  libgif-dev; do
  [[ "$dev_depends" == *"$pkg"* ]] || fail "hsri3d-dev Depends lacks $pkg: $dev_depends"
done

dpkg-deb --contents "$runtime" | awk '{print $NF}' > "$tmp/runtime.files"
dpkg-deb --contents "$dev" | awk '{print $NF}' > "$tmp/dev.files"
for f in ./usr/bin/hsri3d ./usr/share/hsri3d/report.bundle.js ./usr/share/man/man1/hsri3d.1 \
  ./usr/share/man/man1/hsri3d-run.1 ./usr/share/hsri3d/examples/a045.deck; do
  grep -qxF "$f" "$tmp/runtime.files" || fail "hsri3d lacks $f"
done
for f in ./usr/lib/libhsri3d_simulation.a ./usr/include/hsri3d/deck/deck.h \
  ./usr/lib/cmake/hsri3d/hsri3dConfig.cmake ./usr/lib/cmake/hsri3d/hsri3d-targets.cmake; do
  grep -qxF "$f" "$tmp/dev.files" || fail "hsri3d-dev lacks $f"
done
if grep -q "^./usr/\(include\|lib\)/" "$tmp/runtime.files"; then
  fail "hsri3d holds development files: $(grep "^./usr/\(include\|lib\)/" "$tmp/runtime.files")"
fi

# The packaged program, unpacked into a folder of its own, finds its packaged bundle.
dpkg-deb --extract "$runtime" "$tmp/root"
cd "$tmp"
unset HSRI3D_WEB_BUNDLE
"$tmp/root/usr/bin/hsri3d" check "$tmp/root/usr/share/hsri3d/examples/a045.deck" > check.out ||
  fail "the packaged hsri3d check"
"$tmp/root/usr/bin/hsri3d" report "$tmp/root/usr/share/hsri3d/examples/a045.deck" \
  -o a045.html > report.out || fail "the packaged hsri3d report"
head -c 4096 "$tmp/root/usr/share/hsri3d/report.bundle.js" | tail -c 200 > bundle.part
grep -qF -f bundle.part a045.html || fail "the report does not embed the packaged bundle"
echo "hsri3d_${version}_${arch}.deb (Depends: $depends) and hsri3d-dev_${version}_${arch}.deb"
