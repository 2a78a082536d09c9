#!/bin/sh
# Configures (once) and builds everything into build/ with Ninja and ccache.
set -eu
cd "$(dirname "$0")/.."
[ -f build/build.ninja ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build
