// The model behind --budget (render/budget.h), fitted to the tradeoff
// sweeps by `python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv`
// (bash tools/budget.sh), which prints this table and writes the fit
// against the measurements to docs/budget-model.md. Costs
// are in calibration samples: GPU ones (gpu/calibration.h) for the GPU
// stages, CPU ones (core/cpu_calibration.h, per thread) for the host's.
// The sweep: six scenes (cornell, cornell-glossy, gallery, hall, kitchen,
// tableau) at 128x128.
#pragma once

#include <cstdint>

namespace vsl::budget_model {

// Progressive VSL's per-pass configurations. One pass's relMSE on a scene
// is relmse_scale * V^kPtVarianceExponent, V the path tracer's one-pass
// relMSE (the pilot's estimate), fitted over the sweeps' scenes.
struct VslPass {
  std::uint64_t lights;
  int rows, cols;
  double relmse_scale;
};
inline constexpr VslPass kVslPasses[] = {
    {1000, 300, 100, 0.006597},
    {2500, 300, 300, 0.003987},
    {10000, 300, 300, 0.003184},
    {40000, 300, 1000, 0.003014},
};
inline constexpr double kPtVarianceExponent = 0.591;
// relMSE of the running mean ~ passes^kPassExponent.
inline constexpr double kPassExponent = -0.224;

// A VSL pass's cost.
inline constexpr double kGpuFixed = 0;              // GPU samples per pass
inline constexpr double kGpuPerPixelColumn = 17.5;  // per (pixel, column): default 512x512 renders' columns (kitchen 17.3, cornell-glossy 17.6)
inline constexpr double kGpuPerColumnView = 3.233e+04;  // per shadow-mapped column, times triangles^kTriangleExponent
inline constexpr double kTriangleExponent = 0.3;    // vsl bench's scale/ cases: culled, simplified
inline constexpr double kCpuFixed = 9.024e+06;          // CPU samples per pass, per thread
inline constexpr double kCpuPerLight = 0.02965;             // tracing and sizing one light
inline constexpr double kCpuPerRowLight = 8.895;           // one (row, light) of the reduced matrix

}  // namespace vsl::budget_model
