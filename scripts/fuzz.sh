#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan, FETALPRINT_FUZZ=ON) in build-fuzz/ and runs each one for
# SECONDS (default 20), one after another, from its seed corpus in fuzz/corpus/<target>/. New inputs go to
# build-fuzz/corpus/<target>/ (the checked-in seeds are never changed); a crash, leak, timeout or out-of-memory
# input goes to build-fuzz/findings/<target>/. Prints executions and findings per target; exits 1 on any finding.
# FUZZ_SEED fixes libFuzzer's seed (the test command uses 1) and makes a run repeat: no corpus reloading, one thread,
# and address space randomisation off (setarch -R), since trace-cmp feeds stack addresses into the mutations. A run
# then tries the same inputs in the same order on every machine, a slower one a prefix of a faster one's (from an
# empty build-fuzz/corpus/, as in CI). Unset, every run explores from a new random seed.
#   scripts/fuzz.sh [SECONDS]        FUZZ_TARGETS="nrrd stl" scripts/fuzz.sh 600        FUZZ_SEED=1 scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build_dir=${FUZZ_BUILD_DIR:-build-fuzz}
read -r -a targets <<<"${FUZZ_TARGETS:-metaimage nrrd nifti kretz zip dicom stl}"

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ is missing (scripts/setup.sh installs clang and libclang-rt-14-dev)" >&2
  exit 1
fi
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFETALPRINT_FUZZ=ON \
  -DFETALPRINT_BUILD_TESTS=OFF -DFETALPRINT_BUILD_BENCHMARKS=OFF -DFETALPRINT_BUILD_APP=OFF \
  -DFETALPRINT_BUILD_GL=OFF -DFETALPRINT_DICOM_MODULE=OFF >/dev/null
cmake --build "$build_dir" -j"${JOBS:-2}" --target fetalprint_fuzz

# The targets write each input to files under here (tmpfs when there is one); a crashed target leaves its files.
scratch_base=/dev/shm
[ -d "$scratch_base" ] && [ -w "$scratch_base" ] || scratch_base=${TMPDIR:-/tmp}
scratch=$(mktemp -d "$scratch_base/fetalprint-fuzz.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

fixed_layout=()
if [ -n "${FUZZ_SEED:-}" ]; then
  # One thread: how threads meet changes hit counts (coverage), never results, which are the same for any count.
  export FETALPRINT_THREADS=1
  if setarch "$(uname -m)" -R true 2>/dev/null; then
    fixed_layout=(setarch "$(uname -m)" -R)
  else
    echo "fuzz: setarch -R is not allowed here; a seeded run will not repeat exactly" >&2
  fi
fi

failed=0
summary=()
for target in "${targets[@]}"; do
  binary="$build_dir/fuzz/fuzz_$target"
  work="$build_dir/corpus/$target"
  findings="$build_dir/findings/$target"
  log="$build_dir/fuzz-$target.log"
  mkdir -p "$work" "$findings"
  dict=()
  if [ -f "fuzz/dict/$target.dict" ]; then dict=(-dict="fuzz/dict/$target.dict"); fi
  seed=()
  if [ -n "${FUZZ_SEED:-}" ]; then seed=(-seed="$FUZZ_SEED" -reload=0); fi
  echo "== fuzz $target for ${seconds}s (log: $log)"
  status=0
  # -max_len: seeds are a few hundred bytes; 64 KiB leaves room for long headers and data without slowing down.
  FETALPRINT_FUZZ_SCRATCH="$scratch" timeout $((seconds + 120)) "${fixed_layout[@]}" "$binary" "${dict[@]}" "${seed[@]}" \
    -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$work" "fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  executions=$(grep -a -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || true)
  corpus=$(find "$work" -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  line="$target: ${executions:-?} executions, corpus $corpus inputs, $found findings"
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    line="$line -- FAILED (exit $status); see $log and $findings/"
    grep -a -E 'ERROR: |runtime error|SUMMARY' "$log" | head -5 || true
  fi
  summary+=("$line")
done

echo "== fuzz summary (${seconds}s per target)"
printf '  %s\n' "${summary[@]}"
exit "$failed"
