#include "core/cpu_calibration.h"

#include <algorithm>
#include <chrono>

namespace vsl {

namespace {

// 8 independent chains of 18 FMAs (2 FLOP each): 288 FLOP per sample, as
// the GPU's calibration sample (shaders/calibrate.comp).
double one_run(unsigned samples, float& sink) {
  float a[8] = {1.0f, 1.1f, 1.2f, 1.3f, 1.4f, 1.5f, 1.6f, 1.7f};
  const auto t = std::chrono::steady_clock::now();
  for (unsigned s = 0; s < samples; ++s)
    for (int k = 0; k < 18; ++k)
      for (float& x : a) x = x * 0.999f + 0.0001f;
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  for (float x : a) sink += x;
  return sec;
}

}  // namespace

CpuCalibration run_cpu_calibration(unsigned samples) {
  volatile float keep = 0.0f;
  float sink = 0.0f;
  double t[3];
  for (double& x : t) x = one_run(samples, sink);
  keep = sink;
  (void)keep;
  std::sort(t, t + 3);
  CpuCalibration c;
  c.seconds = t[1];
  c.ns_per_sample = samples ? t[1] * 1e9 / double(samples) : 0.0;
  return c;
}

}  // namespace vsl
