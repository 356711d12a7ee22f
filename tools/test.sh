#!/usr/bin/env bash
# Builds vsl and runs the whole test suite: the CTest suite (every test under
# the Khronos validation layer, failing on any message), the same suite built
# with AddressSanitizer and UBSan, and 60 s of libFuzzer on the glTF loader.
# `bash tools/test.sh --fast` runs the CTest suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
build=${VSL_BUILD_DIR:-build}
start=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
echo "test suite: $(( $(date +%s) - start )) s"
if [ "${1:-}" = "--fast" ]; then exit 0; fi
start=$(date +%s)
bash tools/test_sanitized.sh
start=$(date +%s)
bash tools/fuzz.sh "${VSL_FUZZ_SECONDS:-60}"
echo "fuzzing: $(( $(date +%s) - start )) s, no crash"
