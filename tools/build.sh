#!/usr/bin/env bash
# Configures and builds vsl (Release, with tests) in ./build. Incremental.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${VSL_BUILD_DIR:-build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
fi
cmake --build "$build" -j"$(nproc)"
