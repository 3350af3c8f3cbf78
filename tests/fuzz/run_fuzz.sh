#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang in their own build
# directory and fuzzes each for a bounded time (README.md here).
#
#   bash tests/fuzz/run_fuzz.sh                      # every target, 600 s each
#   bash tests/fuzz/run_fuzz.sh --seconds 30 --target world --target fleet_csv
#   bash tests/fuzz/run_fuzz.sh --build-only         # what ctest's fuzz.build does
#
# Options: --build-dir DIR (default build-fuzz/), --target NAME (repeat;
# default all), --seconds N per target, --runs N (stop after N inputs: the
# ctest runs use a fixed seed and input count, so they are reproducible),
# --seed N (default 1), --build-only, --no-build, --jobs N.
# Prints one line per target: executions, coverage (edges), features,
# corpus size, crash. Exit 0 when no target crashed, 1 on a crash (the
# input is in DIR/artifacts/NAME/), 77 when clang or libFuzzer is missing.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build_dir="$repo/build-fuzz"
targets=()
seconds=600
runs=-1
seed=1
build=1
run=1
jobs="${SWARM_JOBS:-2}"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --target) targets+=("$2"); shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --build-only) run=0; shift ;;
    --no-build) build=0; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "run_fuzz: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(scenario world vehicle planner poi_csv poi_yaml toptw tsptw fleet_csv dds_validate dds_convert map_update live_map)
fi

clangxx="$(command -v clang++ || command -v clang++-14 || true)"
clangc="$(command -v clang || command -v clang-14 || true)"
if [[ -z "$clangxx" || -z "$clangc" ]]; then
  echo "run_fuzz: clang not installed (apt-get install clang libclang-rt-14-dev): skipped" >&2
  exit 77
fi
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    "$clangxx" -x c++ -fsanitize=fuzzer - -o /dev/null 2>/dev/null; then
  echo "run_fuzz: libFuzzer runtime missing (apt-get install libclang-rt-14-dev): skipped" >&2
  exit 77
fi

if [[ $build -eq 1 ]]; then
  launcher=()
  if command -v ccache > /dev/null; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  mkdir -p "$build_dir"
  cmake -S "$repo" -B "$build_dir" -DSWARM_FUZZ_BUILD=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_C_COMPILER="$clangc" "${launcher[@]}" \
    > "$build_dir/configure.log" 2>&1 || { cat "$build_dir/configure.log"; exit 1; }
  names=()
  for t in "${targets[@]}"; do names+=("fuzz_$t"); done
  cmake --build "$build_dir" -j "$jobs" --target "${names[@]}"
fi
[[ $run -eq 1 ]] || exit 0

crashed=0
printf '%-13s %8s %10s %8s %7s %7s %6s %s\n' target seconds executions exec/s cov ft corpus crash
for t in "${targets[@]}"; do
  bin="$build_dir/bin/fuzz/fuzz_$t"
  [[ -x "$bin" ]] || { echo "run_fuzz: $bin not built" >&2; exit 1; }
  work="$build_dir/corpus/$t"
  artifacts="$build_dir/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  log="$build_dir/fuzz-$t.log"
  start=$(date +%s)
  status=0
  # The work corpus grows across runs; the seeds (and every input that
  # once crashed) come from the source tree.
  "$bin" -seed="$seed" -max_total_time="$seconds" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$work" "$repo/tests/fuzz/corpus/$t" > "$log" 2>&1 || status=$?
  wall=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo 0)
  ft=$(grep -o 'ft: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo 0)
  corp=$(grep -o 'corp: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo 0)
  rate=$(( wall > 0 ? ${execs:-0} / wall : ${execs:-0} ))
  crash=no
  if [[ $status -ne 0 ]]; then
    crash="yes: $(ls -t "$artifacts" | head -1) (log $log)"
    crashed=1
  fi
  printf '%-13s %8s %10s %8s %7s %7s %6s %s\n' "$t" "$wall" "${execs:-0}" "$rate" "${cov:-0}" \
    "${ft:-0}" "${corp:-0}" "$crash"
done
exit $crashed
