#!/usr/bin/env bash
# Bounded libFuzzer run of the file loaders (memory index, world, paths, cameras).
#   scripts/fuzz.sh [seconds per target, default 60]
# Builds build-fuzz with clang and -fsanitize=fuzzer,address,undefined, runs each
# target from its seed corpus (test/fuzz/corpus/<target>) and copies any crasher
# into test/fuzz/regressions/<target>/ (replayed by the fuzz_replay_test ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
BUILD=build-fuzz
SAN="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$SAN -fsanitize=fuzzer-no-link" -DCMAKE_CXX_FLAGS="$SAN -fsanitize=fuzzer-no-link" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" -DCMAKE_SHARED_LINKER_FLAGS="$SAN" \
  -DVMNAV_BUILD_FUZZERS=ON -DVMNAV_BUILD_BENCH=OFF -DVMNAV_BUILD_APPS=OFF >/dev/null
TARGETS="memory world paths camera_yaml camera_xml"
cmake --build "$BUILD" -j2 --target $(for t in $TARGETS; do echo fuzz_$t; done)
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in $TARGETS; do
  work="$BUILD/fuzz-work/$t"
  rm -rf "$work/artifacts"  # findings of earlier runs are already in test/fuzz/regressions
  mkdir -p "$work/corpus" "$work/artifacts"
  echo "== fuzz_$t: ${SECONDS_PER_TARGET}s" >&2
  set +e
  "$BUILD/test/fuzz/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=4096 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
    "$work/corpus" "test/fuzz/corpus/$t" 2>"$work/log.txt"
  rc=$?
  set -e
  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^Done" "$work/log.txt" >&2 || true
  shopt -s nullglob
  crashers=("$work"/artifacts/*)
  if ((${#crashers[@]})); then
    mkdir -p "test/fuzz/regressions/$t"
    cp "${crashers[@]}" "test/fuzz/regressions/$t/"
    echo "fuzz_$t: ${#crashers[@]} finding(s) copied to test/fuzz/regressions/$t (log: $work/log.txt)" >&2
    status=1
  elif ((rc != 0)); then
    echo "fuzz_$t: exited with $rc (log: $work/log.txt)" >&2
    status=1
  fi
done
exit $status
