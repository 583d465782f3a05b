#!/usr/bin/env bash
# Builds the benchmarks and prints a table of medians (5 repetitions) for every stage on the phantom.
# Extra arguments go to the benchmark binaries (e.g. --benchmark_filter=Components). The app is built for
# fetalprint_bench_app (the preview and export latencies; it needs no display).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >/dev/null
BUILD_DIR=build-bench BUILD_TYPE=Release scripts/build.sh -DFETALPRINT_BUILD_APP=ON -DFETALPRINT_BUILD_TESTS=OFF -DFETALPRINT_BUILD_BENCHMARKS=ON
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
for bench in build-bench/bench/fetalprint_bench_*; do
  [ -x "$bench" ] || continue
  echo "== $(basename "$bench")"
  "$bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@" 2>/dev/null |
    awk '/_median/ || /^Benchmark/ || /^---/'
done
