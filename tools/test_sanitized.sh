#!/usr/bin/env bash
# Builds the suite with AddressSanitizer and UBSan (build-asan/) and runs it:
# every test but
#  - the estimator-agreement suite (Agreement.*: Monte Carlo runs that the
#    main build has checked, 4x slower here, on code the other tests also
#    drive);
#  - for the same reason, six long convergence and variance tests, each with
#    a short sibling that runs here on the same code: Convergence.*, the
#    furnace's every-method reading, progressive VSL's error curve, the
#    heavy-tailed pass variance and the BRDF sampler's chi-square (452 of
#    this suite's 1,025 test-seconds before they left it);
#  - --budget's timing tests (its equal-time comparison, its 8 and 30 s
#    bands and the viewer's budget: the sanitizers slow the host code 3x and
#    lavapipe not at all, so planning may outlast the budget and the model's
#    choice means nothing here; the main build runs them),
# under core validation (the main run covers synchronization validation).
# Undefined behaviour aborts. Leak checking is off: Mesa's LLVM and the
# loader keep allocations alive past exit by design; use-after-free,
# overflows and UB all still fail.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
# -O1 -g1: what ASan recommends, and half the compile time of -O2 -g on 2 cores.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DVSL_SANITIZE=ON \
    -DVSL_TEST_VALIDATION=1 > /dev/null
fi
start=$(date +%s)
# The suite needs the tests and the vsl binary only (not the sweeps in sweeps/).
cmake --build "$build" -j"$(nproc)" --target vsl_tests vsl > "$build.log" 2>&1 || { tail -40 "$build.log"; exit 1; }
echo "sanitized build: $(( $(date +%s) - start )) s"

excluded='Agreement\.|Convergence\.|FurnaceScene\.ReadsOneEverywhere|ProgressiveVsl\.ErrorFallsPastThePlainVslFloor'
excluded+='|Budget\.PassVarianceOfAHeavyTailedScene|Sampling\.BrdfSampleMatchesPdfChi2'
excluded+='|BudgetCli\.EndsWithin|BudgetCli\.Longer|ViewCli\.Budget'
start=$(date +%s)
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 900 \
  -E "$excluded"

echo "sanitized test suite: $(( $(date +%s) - start )) s"
