#!/usr/bin/env bash
# Installs collbing's robot-side libraries (collbing::demircf, collbing::organization and what
# they need) into a temporary prefix, then builds and runs the example consumer
# examples/demircf-bus against the installed package twice: with CMake (find_package(collbing))
# and with pkg-config (collbing.pc). Fails if an installed file names this source tree.
#   tools/test-install.sh            uses BUILD_DIR (default build), configuring it if needed
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
build=${BUILD_DIR:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
if [[ ! -f $build/CMakeCache.txt ]]; then
  # Only what is installed: DEMiR-CF and the organization layer, no simulator, no tests.
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
    -DCOLLBING_BUILD_SIMULATOR=OFF -DCOLLBING_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j2
cmake --install "$build" --prefix "$prefix" >/dev/null
echo "installed into $prefix:"
(cd "$prefix" && find . -type f ! -name '*.h' | sort | sed 's/^/  /')

if grep -rl --exclude='*.a' "$src" "$prefix"; then
  echo "FAIL: the installed files above name the source tree $src" >&2
  exit 1
fi

# 1. CMake: the example's own CMakeLists.txt, nothing of this tree but the prefix.
cmake -S examples/demircf-bus -B "$tmp/cmake-example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$tmp/cmake-example"
"$tmp/cmake-example/demircf_bus"

# 2. pkg-config: one compiler command.
export PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name collbing.pc)")
"${CXX:-c++}" -std=c++20 examples/demircf-bus/main.cpp $(pkg-config --cflags --libs collbing) \
  -o "$tmp/pc-example"
"$tmp/pc-example" >/dev/null
echo "test-install: the example consumer builds and runs with CMake and with pkg-config"
