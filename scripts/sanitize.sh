#!/usr/bin/env bash
# Builds vmnav with AddressSanitizer + UndefinedBehaviorSanitizer into build-asan
# and runs the unit tests there (ctest -L unit), plus any extra ctest arguments:
#   scripts/sanitize.sh [-R closed_loop_...]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=build-asan
SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$SAN" -DCMAKE_CXX_FLAGS="$SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DVMNAV_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD" -j2
# Leak checking is off: OSMesa and the GL dispatch keep global allocations.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
if (($#)); then
  ctest --test-dir "$BUILD" --output-on-failure "$@"
else
  ctest --test-dir "$BUILD" --output-on-failure -L unit
fi
