#!/usr/bin/env bash
# Builds BehaviorTree.CPP (the source folder given as $1) once, as a static
# library with tools, examples, tests, Groot and SQLite off, and installs it
# into a cache outside the clone: ${XDG_CACHE_HOME:-$HOME/.cache}/lrpd-btcpp/<version>.
# Rebuilds only when the cache is missing. Prints the install prefix.
set -euo pipefail
src=$(cd "${1:?usage: btcpp-build.sh BTCPP_SOURCE_DIR}" && pwd)
version=$(basename "$src")
cache=${XDG_CACHE_HOME:-$HOME/.cache}/lrpd-btcpp/$version
if [ -f "$cache/install/.complete" ] && [ -f "$cache/install/lib/libtinyxml2.a" ]; then
  echo "$cache/install"
  exit 0
fi
if ! command -v cmake >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
  echo "btcpp-build: installing cmake" >&2
  apt-get install -y cmake >/dev/null 2>&1 || { apt-get update >/dev/null 2>&1 && apt-get install -y cmake >/dev/null 2>&1; } || true
fi
command -v cmake >/dev/null 2>&1 || { echo "btcpp-build: cmake missing (apt-get install -y cmake)" >&2; exit 1; }
command -v g++ >/dev/null 2>&1 || { echo "btcpp-build: g++ missing (apt-get install -y g++)" >&2; exit 1; }
rm -rf "$cache/build" "$cache/install"
mkdir -p "$cache/build"
jobs=$(nproc 2>/dev/null || echo 2)
{
  nice -n 19 cmake -S "$src" -B "$cache/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$cache/install" \
    -DBTCPP_SHARED_LIBS=OFF -DBTCPP_BUILD_TOOLS=OFF -DBTCPP_EXAMPLES=OFF \
    -DBUILD_TESTING=OFF -DBTCPP_UNIT_TESTS=OFF -DBTCPP_GROOT_INTERFACE=OFF -DBTCPP_SQLITE_LOGGING=OFF
  nice -n 19 cmake --build "$cache/build" -j "$jobs"
  nice -n 19 cmake --install "$cache/build"
  # The static library needs its bundled third-party archives (tinyxml2, minitrace).
  find "$cache/build/3rdparty" -name 'lib*.a' -exec cp {} "$cache/install/lib/" \;
} >"$cache/build.log" 2>&1 || { echo "btcpp-build: failed, see $cache/build.log" >&2; tail -20 "$cache/build.log" >&2; exit 1; }
touch "$cache/install/.complete"
echo "$cache/install"
