#!/usr/bin/env bash
# Builds the Debian package servo_<version>_amd64.deb into ${PACKAGE_DIR:-<build>/packages}:
# configures ${BUILD_DIR:-build} with the /usr prefix (the package's layout;
# no source is recompiled for it), builds the programs, then runs cpack -G DEB.
# Prints the path of the package on its last line.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${BUILD_DIR:-$root/build}")
out=$(realpath -m "${PACKAGE_DIR:-$build/packages}")
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr >/dev/null
cmake --build "$build" -j"${JOBS:-$(nproc)}" --target servo_package_programs
mkdir -p "$out"
(cd "$build" && cpack -G DEB -B "$out" >"$out/cpack.log") ||
  { cat "$out/cpack.log" >&2; echo "package.sh: cpack failed" >&2; exit 1; }
rm -rf "$out/_CPack_Packages"
version=$(sed -n 's/^project(servo VERSION \([0-9.]*\).*/\1/p' "$root/CMakeLists.txt")
deb="$out/servo_${version}_$(dpkg --print-architecture).deb"
[[ -f $deb ]] || { cat "$out/cpack.log" >&2; echo "package.sh: $deb was not made" >&2; exit 1; }
echo "$deb"
