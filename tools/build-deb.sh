#!/usr/bin/env bash
# The Debian package of the control library (make deb): vofleet::control built control-only
# (no FCL) for /usr, packed with CPack: headers, the static library, the CMake package and the
# pkg-config file. Needs Debian's cmake, ninja, g++, libeigen3-dev and dpkg-deb.
#
#   tools/build-deb.sh [BUILD_DIR [OUT_DIR]]    default build/deb and dist
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/deb}
out=${2:-dist}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOFLEET_CONTROL_ONLY=ON -DBUILD_TESTING=OFF \
  -DCMAKE_INSTALL_PREFIX=/usr > "$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 1; }
cmake --build "$build"
rm -f "$build"/*.deb
(cd "$build" && cpack -G DEB > cpack.log 2>&1) || { cat "$build/cpack.log" >&2; exit 1; }
mkdir -p "$out"
cp "$build"/*.deb "$out"/
ls "$out"/*.deb
