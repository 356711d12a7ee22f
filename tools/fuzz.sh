#!/usr/bin/env bash
# Fuzzes the glTF/GLB loader with libFuzzer (clang, ASan, UBSan) for a bounded
# time: `bash tools/fuzz.sh [SECONDS]` (default 60). Seeds: the committed test
# scenes, the malformed corpus, the shipped assets and the compressed-geometry
# scenes (Draco, meshopt, quantized) that vsl-fuzz-seeds writes; new inputs go to
# build-fuzz/corpus. Exit status nonzero on any crash or sanitizer report,
# whose reproducer libFuzzer writes as build-fuzz/crash-*.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake -S . -B build-fuzz -G "Unix Makefiles" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVSL_FUZZ=ON -DVSL_BUILD_TESTS=OFF > build-fuzz.log 2>&1 ||
  { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz --target vsl-fuzz-loader vsl-fuzz-seeds -j"$(nproc)" >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
mkdir -p build-fuzz/corpus build-fuzz/seeds
cd build-fuzz
ASAN_OPTIONS=detect_leaks=0 ./vsl-fuzz-seeds seeds
# detect_leaks=0: tinygltf and the C++ runtime keep caches alive at exit.
ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ./vsl-fuzz-loader -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
  -dict=../fuzz/gltf.dict corpus seeds ../tests/data ../tests/data/malformed ../assets 2>&1 | tail -25
exit "${PIPESTATUS[0]}"
