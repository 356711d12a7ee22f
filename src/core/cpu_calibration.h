// The host's own unit of work, as bench/calibration.h is the device's: the
// time of one "CPU calibration sample", 288 FLOP of dependent FMA chains on
// one thread. Host stages (light tracing, MRCS rows, the path tracer)
// measured in it carry over to another machine (render/budget.h).
#pragma once

namespace vsl {

struct CpuCalibration {
  double ns_per_sample = 0.0;
  double seconds = 0.0;
};

// `samples` samples per run (2^18: about 8 ms on this machine's cores); the median of three runs.
CpuCalibration run_cpu_calibration(unsigned samples = 1u << 18);

}  // namespace vsl
