// The model behind --budget (render/budget.h), fitted by
// tools/fit_budget.py (bash tools/budget.sh), which prints this table and
// writes the fit against the measurements to docs/budget-model.md: the cost
// to vsl-budget-cost's passes of these configurations at 128x128 and
// 512x512, the error to the tradeoff sweep (128x128). Costs are in
// calibration samples: GPU ones (gpu/calibration.h) for the GPU stages, CPU
// ones (core/cpu_calibration.h, per thread) for the host's. Both on six
// scenes (cornell, cornell-glossy, gallery, hall, kitchen, tableau).
#pragma once

#include <cstdint>

namespace vsl::budget_model {

// Progressive VSL's per-pass configurations. One pass's relMSE on a scene
// is relmse_pilot_scale * P, P the VSL pilot's relative pass variance
// (below); where the pilot measured none, relmse_scale *
// V^kPtVarianceExponent, V the path tracer's one-pass relMSE (its pilot's
// estimate). Both fitted over the sweeps' scenes. Its columns cost
// gpu_per_pixel_column GPU samples per (pixel, column): per configuration,
// as their lights' widths (and so the culling and the balance heuristic's
// iterations) differ.
struct VslPass {
  std::uint64_t lights;
  int rows, cols;
  double relmse_scale;
  double relmse_pilot_scale;
  double gpu_per_pixel_column;
};
inline constexpr VslPass kVslPasses[] = {
    {1000, 300, 100, 0.006428, 0.9456, 8.625},
    {2500, 300, 300, 0.003908, 0.5749, 7.8},
    {10000, 300, 300, 0.003098, 0.4557, 5.864},
    {10000, 300, 1000, 0.002243, 0.33, 6.346},
    {40000, 300, 1000, 0.002486, 0.3657, 5.679},
};

// The VSL pilot: kVslPilotPasses small independent VSL renders of about
// kVslPilotPixels (the image's aspect), whose per-pixel variance between
// them measures how hard the scene is for VSL itself; the first also builds
// the pipelines a first pass needs. Held out scene by scene it predicts one
// pass's relMSE within 1.90x (rms, one run's estimate), where V gives 2.59x
// (docs/budget-model.md: the kitchen 0.20x, the gallery 2.5x). Measured
// alternatives (vsl-budget-cost --pilot with these constants changed; one
// run's 2-pass estimate, held out): 1,000 lights, 100 rows and columns
// 1.96x at 0.1-0.4 s a render; 250 lights with 30 rows and columns 1.90x
// at about a third of that; at 256 pixels 2.04x; with 64^2 shadow maps
// 1.93x; 100 lights with 20 rows and columns 2.26x. Four passes instead of
// two: no better.
inline constexpr double kVslPilotPixels = 1024;
inline constexpr std::uint64_t kVslPilotLights = 250;
inline constexpr int kVslPilotRows = 30, kVslPilotCols = 30, kVslPilotShadowRes = 128;
inline constexpr int kVslPilotPasses = 2;
inline constexpr double kPtVarianceExponent = 0.558;
// relMSE of the running mean ~ passes^kPassExponent.
inline constexpr double kPassExponent = -0.225;

// A VSL pass's cost (beside each configuration's per-(pixel, column) one).
// No per-light term: every configuration has 300 rows, so the fit cannot
// tell tracing and sizing a light from its rows.
inline constexpr double kGpuFixed = 0;               // GPU samples per pass
inline constexpr double kGpuPerColumn = 1.647e+05;   // per shadow-mapped column: its cube map
inline constexpr double kGpuPerColumnView = 1.198e+04;  // per column, times triangles^kTriangleExponent
inline constexpr double kTriangleExponent = 0.3;     // vsl bench's scale/ cases: culled, simplified
inline constexpr double kCpuFixed = 8.024e+06;       // CPU samples per pass, per thread
inline constexpr double kCpuPerRowLight = 12.92;     // one (row, light) of the reduced matrix, with its light

}  // namespace vsl::budget_model
