#!/bin/sh
# Configures (once) and builds everything with Ninja and ccache:
#   scripts/build.sh              the release build, in build/
#   scripts/build.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer (with
#                                 float-cast-overflow, which GCC's "undefined" leaves out),
#                                 any report fatal, in build-sanitize/
#   scripts/build.sh --headless   WMR_BUILD_GUI=OFF: core, the CLI and the emulator, which
#                                 need no Qt, in build-headless/
#   scripts/build.sh --tsan       ThreadSanitizer, in build-tsan/
# Arguments after the mode go to `cmake --build` (e.g. `--target tests-threads`).
set -eu
cd "$(dirname "$0")/.."
mode=${1:-}
case "$mode" in --sanitize | --headless | --tsan) shift ;; esac
if [ "$mode" = "--sanitize" ]; then
  dir=build-sanitize
  flags="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer"
  # -O1 -g1, as for ThreadSanitizer below: the sanitizers' checks are the cost that matters,
  # and line tables are all a report needs to name the file and the line. Against -O2 -g it
  # compiles in 40-52 % less time (docs/reliability.md).
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DWMR_SANITIZER=address
elif [ "$mode" = "--tsan" ]; then
  # -O1: ThreadSanitizer's own slowdown (5-15x) is the cost that matters; -O2 buys little.
  # -g1: line tables, enough for a report's stacks.
  dir=build-tsan
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" \
    -DWMR_SANITIZER=thread
elif [ "$mode" = "--headless" ]; then
  dir=build-headless
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DWMR_BUILD_GUI=OFF
else
  dir=build
  [ -f "$dir/build.ninja" ] || cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$dir" "$@"
