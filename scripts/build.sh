#!/bin/sh
# Configures (once) and builds everything with Ninja and ccache:
#   scripts/build.sh              the release build, in build/
#   scripts/build.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer (with
#                                 float-cast-overflow, which GCC's "undefined" leaves out),
#                                 any report fatal, in build-sanitize/
#   scripts/build.sh --headless   WMR_BUILD_GUI=OFF: core, the CLI and the emulator, which
#                                 need no Qt, in build-headless/
set -eu
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
elif [ "${1:-}" = "--headless" ]; then
  dir=build-headless
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DWMR_BUILD_GUI=OFF
else
  dir=build
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$dir"
