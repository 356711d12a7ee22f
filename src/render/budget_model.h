// The model behind --budget (render/budget.h), fitted by
// tools/fit_budget.py (bash tools/budget.sh), which prints this table and
// writes the fit against the measurements to docs/budget-model.md: the cost
// to vsl-budget-cost's passes of these configurations at 32x32, 128x128
// and 512x512, the error to the tradeoff sweep (128x128). Costs are in
// calibration samples: GPU ones (gpu/calibration.h) for the GPU stages, CPU
// ones (core/cpu_calibration.h, per thread) for the host's, except the
// rows, which the probe times on the scene itself. All on six scenes
// (cornell, cornell-glossy, gallery, hall, kitchen, tableau).
#pragma once

#include <cstdint>

namespace vsl::budget_model {

// Progressive VSL's per-pass configurations. One pass's relMSE on a scene
// is relmse_pilot_scale * P, P the VSL pilot's relative pass variance
// (below), where the budget affords the pilot; otherwise relmse_scale *
// V^kPtVarianceExponent, V the path tracer's one-pass relMSE (its pilot's
// estimate). Both fitted over the sweeps' scenes. Its columns cost
// gpu_per_pixel_column GPU samples per (pixel, column): per configuration,
// as their lights' widths (and so the culling and the balance heuristic's
// iterations) differ. Its rows cost row_scale times the probe's measured
// seconds per (row, light) (below) per (row, light): the rows are the
// scene's own shading on the host, 5.7x apart between the six scenes.
struct VslPass {
  std::uint64_t lights;
  int rows, cols;
  double relmse_scale;
  double relmse_pilot_scale;
  double gpu_per_pixel_column;
  double row_scale;
};
inline constexpr VslPass kVslPasses[] = {
    {1000, 300, 100, 0.006286, 2.194, 6.173, 1.544},
    {2500, 300, 300, 0.003806, 1.328, 5.195, 1.295},
    {10000, 300, 300, 0.003036, 1.06, 4.668, 0.731},
    {10000, 300, 1000, 0.002211, 0.7718, 4.679, 1.002},
    {40000, 300, 1000, 0.00287, 1.002, 4.665, 0.5979},
};

// The VSL pilot: kVslPilotPasses small independent VSL renders of about
// kVslPilotPixels (the image's aspect), whose per-pixel variance between
// them measures how hard the scene is for VSL itself. Held out scene by
// scene it predicts one pass's relMSE within 1.96x (rms), where V gives
// 2.59x (docs/budget-model.md: the kitchen 0.20x, the gallery 2.5x). It
// costs 0.1-0.4 s a pass, so it runs from kVslPilotMinSeconds on. Run from
// 6 s, the check (docs/budget.md) found 17 of 18 runs at 30 s within noise
// of the best (11 in the run before, without it), but 9 of 18 at 8 s (11
// before), where it took up to a tenth of the budget and the hall's one
// pass then ended at 1.11 T. Rerun from 6 s against the sweep remade on
// the check's machine: 12 of 18 at 8 s, against 13 from 15 s (the gallery
// took the path tracer, but the tableau's seed 3 too, at 1.74x, and the
// Cornell boxes' path tracer had less time). Four passes would give
// 1.81x: not worth the hall's 0.8 s more. A cheaper pilot at every budget (250 lights, 30 rows
// and columns, 1.90x held out; its first render the warm-up) was measured
// and not kept: 26 of 54 within noise, and the tableau at 30 s took VSL in
// every seed (250 lights do not show its 10k-light passes' heavy tail);
// the hall's 2 s planning grew from 0.59 to 0.81 s and its runs to 1.16 T.
// From 6 s again (it was 15 s), with the model refitted to the faster
// renderer: two alternating pairs of 8 s checks (budget_eval.py --budgets
// 8, three seeds) gave 14 and 14 of 18 within noise against 13 and 13,
// geometric mean over the best 1.15x and 1.11x against 1.22x and 1.22x:
// the gallery took the path tracer in two seeds of three (2.2x better),
// the tableau's seed 3 too (1.35x worse); the runs ended at 0.57-0.98 T.
inline constexpr double kVslPilotPixels = 1024;
inline constexpr std::uint64_t kVslPilotLights = 1000;
inline constexpr int kVslPilotRows = 100, kVslPilotCols = 100, kVslPilotShadowRes = 128;
inline constexpr double kVslPilotMinSeconds = 6;
inline constexpr int kVslPilotPasses = 2;
inline constexpr double kPtVarianceExponent = 0.577;
// relMSE of the running mean ~ passes^kPassExponent.
// Measured and not kept: minimising the expected relMSE rather than the
// median the geometric fits give, each VSL prediction times exp(s^2 / 2)
// (s: the held-out log error, 0.953 for the V model and 0.675 for one
// run's pilot, with the pass exponents' spread, 0.082, times ln(passes)):
// against the same sweep in one sitting, 22 of 54 within noise against 29
// (the sweep scaled to the runs' speed; 18 against 20 unscaled), geometric
// mean 1.31x against 1.22x. Its six changed choices went to the
// path tracer at 2 s (cornell-glossy, cornell: worse in five of six); the
// misses it aimed at (the gallery at 8 s, the tableau at 30 s) are 2-6x
// under-predictions, which a 1.26-1.57x factor does not reach.
inline constexpr double kPassExponent = -0.224;

// The probe: the tiny VSL render that also compiles the pipelines before
// the first pass. Its host time in rows, over its rows times lights, is the
// scene's seconds per (row, light) on this machine (about 5 % run to run).
inline constexpr int kProbeSide = 16;
inline constexpr std::uint64_t kProbeLights = 1000;
inline constexpr int kProbeRows = 64, kProbeCols = 8;

// A VSL pass's cost (beside each configuration's per-(pixel, column) and
// rows ones).
inline constexpr double kGpuFixed = 0;             // GPU samples per pass
inline constexpr double kGpuPerColumn = 1.615e+04;   // per shadow-mapped column: its cube map
inline constexpr double kGpuPerColumnView = 3.603e+04;  // per column, times triangles^kTriangleExponent
inline constexpr double kTriangleExponent = 0.3;     // vsl bench's scale/ cases: culled, simplified
inline constexpr double kCpuFixed = 0;               // CPU samples per pass, per thread
// The first pass after the probe also allocates and first touches its
// shadow maps, which later passes reuse (render/shadow_maps.h): GPU samples
// more than the passes after it (the median over vsl-budget-cost's
// configurations, quartiles 6.4e6 and 2.8e7; not tied to the maps'
// bytes).
inline constexpr double kFirstPassSetup = 1.1e7;

}  // namespace vsl::budget_model
