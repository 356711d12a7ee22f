// The `vsl bench` cases, registered with Google Benchmark. GPU cases report
// manual time from the renderer's own timestamp queries around the stage
// they measure; host cases use Google Benchmark's wall clock.
#pragma once

#include "gpu/calibration.h"
#include "gpu/context.h"

namespace vsl {

struct BenchConfig {
  bool quick = false;            // the CI set: < 60 s
  Calibration calibration;       // measured before the cases, for ratio_to_calibration
};

void register_cases(Context& ctx, const BenchConfig& config);

}  // namespace vsl
