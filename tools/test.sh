#!/usr/bin/env bash
# Builds vsl and runs the whole test suite (CTest). Every test runs under the
# Khronos validation layer and fails on any message it prints.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
build=${VSL_BUILD_DIR:-build}
start=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
echo "test suite: $(( $(date +%s) - start )) s"
