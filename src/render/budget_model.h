// The model behind --budget (render/budget.h), fitted to the tradeoff
// sweeps by `python3 tools/fit_budget.py build/tradeoff/tradeoff-*.csv`
// (bash tools/budget.sh), which prints this table and writes the fit
// against the measurements to docs/budget-model.md. Costs
// are in calibration samples: GPU ones (gpu/calibration.h) for the GPU
// stages, CPU ones (core/cpu_calibration.h, per thread) for the host's.
// These are the fit to the sweep of f3c4e53, before the columns' light
// culling; a refit to the sweep rerun after it (the same errors, VSL up to
// 20 % faster) put the fixed cost on the CPU and chose worse at 2 s (5 of 9
// against 8 of 9 in docs/budget.md), so it was not taken.
#pragma once

#include <cstdint>

namespace vsl::budget_model {

// Progressive VSL's per-pass configurations. One pass's relMSE on a scene
// is relmse_scale * V^kPtVarianceExponent, V the path tracer's one-pass
// relMSE there (the pilot's estimate), fitted over the sweeps' scenes.
struct VslPass {
  std::uint64_t lights;
  int rows, cols;
  double relmse_scale;
};
inline constexpr VslPass kVslPasses[] = {
    {1000, 300, 100, 0.006529},
    {2500, 300, 300, 0.004234},
    {10000, 300, 300, 0.003805},
};
inline constexpr double kPtVarianceExponent = 0.698;
// relMSE of the running mean ~ passes^kPassExponent.
inline constexpr double kPassExponent = -0.220;

// A VSL pass's cost.
inline constexpr double kGpuFixed = 3.618e+07;              // GPU samples per pass
inline constexpr double kGpuPerPixelColumn = 17.5;  // per (pixel, column): default 512x512 renders' columns (kitchen 17.3, cornell-glossy 17.6)
inline constexpr double kGpuPerColumnView = 3.459e+04;  // per shadow-mapped column, times triangles^kTriangleExponent
inline constexpr double kTriangleExponent = 0.3;    // vsl bench's scale/ cases: culled, simplified
inline constexpr double kCpuFixed = 0;          // CPU samples per pass, per thread
inline constexpr double kCpuPerLight = 0.02696;             // tracing and sizing one light
inline constexpr double kCpuPerRowLight = 8.045;           // one (row, light) of the reduced matrix

}  // namespace vsl::budget_model
