#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: builds the libFuzzer targets of tests/fuzz (clang, ASan + UBSan, in
# build-sanitize/ as scripts/sanitize.sh does, or MAGSIM_SANITIZE_BUILD_DIR) and runs each for
# SECONDS (default 30), one after the other, starting from its committed seed corpus and dictionary.
# New inputs go to a scratch corpus (fuzz-work/ in the build directory), never into the repository.
# A finding (crash, sanitizer report, timeout > 10 s, allocation > 2 GB, failed MAGSIM_FUZZ_CHECK)
# stops with a non-zero status and the reproducer's path; make it a GoogleTest regression case.
# MAGSIM_FUZZ_TARGETS="fuzz_shc fuzz_cof" runs a subset. Prints the executions per target.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-30}
build=${MAGSIM_SANITIZE_BUILD_DIR:-$root/build-sanitize}
targets=${MAGSIM_FUZZ_TARGETS:-fuzz_shc fuzz_cof fuzz_field_csv fuzz_scenario_yaml fuzz_campaign_spec fuzz_journal fuzz_runs_csv tle_fuzz fuzz_study_config fuzz_yaml_document fuzz_tle_file}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); export CCACHE_BASEDIR=$root; fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_COMPILER=clang++ \
    -DMAGSIM_SANITIZE=ON -DMAGSIM_FUZZ=ON -DMAGSIM_WITH_MPI=OFF -DMAGSIM_BUILD_BENCH=OFF "${launcher[@]}"
fi
# shellcheck disable=SC2086
cmake --build "$build" -j"$(nproc)" --target $targets
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
work="$build/fuzz-work"
total=0
for t in $targets; do
  mkdir -p "$work/corpus/$t" "$work/artifacts"
  dict=()
  [ -f "$root/tests/fuzz/dict/$t.dict" ] && dict=(-dict="$root/tests/fuzz/dict/$t.dict")
  log="$work/$t.log"
  status=0
  "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$t-" "${dict[@]}" "$work/corpus/$t" "$root/tests/fuzz/corpus/$t" \
    >"$log" 2>&1 || status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz.sh: $t: ${runs:-?} executions in ${seconds} s (log $log)"
  if [ "$status" -ne 0 ]; then
    tail -40 "$log"
    echo "fuzz.sh: $t FOUND A PROBLEM (status $status); reproducer in $work/artifacts/" >&2
    exit 1
  fi
  total=$((total + ${runs:-0}))
done
echo "fuzz.sh: all targets clean, $total executions in total"
