// The machine's own unit for shading figures (issue 7): the time of one
// "calibration sample", 288 FLOP of FMA chains plus one 2x2 compare gather
// from a D32 array (shaders/calibrate.comp), measured with GPU timestamps.
// Shading cases report ns_per_sample / calibration as ratio_to_calibration,
// which means the same on any machine.
#pragma once

#include <cstdint>

#include "gpu/context.h"

namespace vsl {

struct Calibration {
  double ns_per_sample = 0.0;  // per (invocation, sample)
  double gflops = 0.0;         // of the FMA part, 288 FLOP per sample
  double seconds = 0.0;        // GPU time of the dispatch
  std::uint64_t samples = 0;
  bool wall_clock = false;     // timestamps implausible: timed on the host instead
};

// One dispatch of `invocations` x `samples_each`.
Calibration run_calibration(Context& ctx, std::uint32_t invocations = 65536, std::uint32_t samples_each = 64);

// The unit: the fastest of three dispatches after a warm-up one (the
// first in a process measured 1.3x slow on lavapipe, 5.7-6.2 ns against
// 4.4-4.6). vsl bench, the tradeoff sweep and --budget all use it.
Calibration calibrate(Context& ctx, std::uint32_t invocations = 65536);

}  // namespace vsl
