#!/usr/bin/env bash
# Sets up, builds and runs every test:
#   1. the release build with warnings as errors: every ctest label (core, gl, app under Xvfb, e2e);
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build of the core, CLI and end-to-end tests;
#   3. short libFuzzer runs of every reader (when scripts/fuzz.sh is present).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== release build"
BUILD_DIR=build scripts/build.sh -DFETALPRINT_WERROR=ON
ctest --test-dir build --output-on-failure -j2 --timeout 900

echo "== sanitizer build (ASan + UBSan)"
BUILD_DIR=build-asan BUILD_TYPE=Debug scripts/build.sh -DFETALPRINT_SANITIZE=ON -DFETALPRINT_BUILD_APP=OFF \
  -DFETALPRINT_BUILD_GL=OFF -DFETALPRINT_BUILD_BENCHMARKS=OFF
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2 -L 'core|e2e' --timeout 900

if [ -x scripts/fuzz.sh ]; then
  echo "== short fuzz runs"
  # A fixed seed: the same mutations here and in CI (exploring is scripts/fuzz.sh with a long time and no seed).
  FUZZ_SEED=${FUZZ_SEED:-1} scripts/fuzz.sh "${FUZZ_SECONDS:-20}"
fi
echo "== all tests passed"
