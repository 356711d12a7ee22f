// --budget SECONDS: the method and per-pass settings that a model of cost
// and error predicts to give the lowest relMSE in that time on this
// machine, run progressively so that it ends within it (docs/budget.md,
// docs/budget-model.md).
//
// Candidates: the path tracer, and progressive VSL with each per-pass
// configuration in render/budget_model.h.
//  - Cost. The path tracer: a pilot of a few passes at a quarter of the
//    resolution per side (16 pixels at least), timed, scaled by the
//    pixels. A VSL pass: the model fitted to the tradeoff sweeps in the
//    machine's own units (the GPU calibration sample for columns and
//    shadow maps; its fitted CPU term is zero), so that it carries over to
//    another device, scaled by the scene's pixels, triangles and lights,
//    plus its rows at the probe's seconds per (row, light) on the scene.
//  - Error. The path tracer: the pilot's per-pixel variance over
//    (mean^2 + 0.01), V, divided by the passes. Progressive VSL: one pass's
//    relMSE p_c P, P the same measure over a VSL pilot's small renders,
//    where the budget affords them (budget_model.h); otherwise a_c V^b (a
//    scene hard for the path tracer is harder for VSL too, less so); times
//    passes^k. p_c, a_c, b and k fitted to the sweeps.
// The probe also compiles the VSL pipelines, so that a first pass costs
// what the model says. The chosen candidate runs with
// time_limit_fits: it stops before a pass that would end past the budget.
#pragma once

#include <string>
#include <vector>

#include "render/renderer.h"
#include "render/settings.h"

namespace vsl {

struct BudgetCandidate {
  std::string name;          // "pt", "vsl-progressive 2500 lights, 300 rows, 300 cols"
  RenderSettings settings;   // what it would run (spp: as many passes as fit)
  double pass_seconds = 0;   // predicted
  double first_pass_setup = 0;  // predicted more for the first (settings.first_pass_setup)
  double pass_margin = 1;    // a pass is planned at pass_seconds times this,
  double single_margin = 1;  // and a plan of one pass at this (no later pass to drop)
  double passes = 0;         // that fit in the budget left so planned
  double relmse = 0;         // predicted after them; +inf where not one pass fits
};

struct BudgetPlan {
  RenderSettings settings;  // the choice, ready for Renderer::render
  std::vector<BudgetCandidate> candidates;
  int chosen = 0;
  double pilot_seconds = 0;      // spent planning (pilot, calibrations, pipelines)
  // Its parts: the two calibrations, the path tracer's pilot, the probe (a tiny VSL
  // render that times the rows and builds the pipelines) and the VSL pilot (--stats:
  // budget.planning).
  double calibration_seconds = 0, pt_pilot_seconds = 0, probe_seconds = 0, vsl_pilot_seconds = 0;
  double pt_pass_variance = 0;   // the pilot's relMSE of one path-traced pass
  int vsl_pilot_passes = 0;      // 0: the budget did not afford the VSL pilot
  double vsl_pass_variance = 0;  // the VSL pilot's P (vsl_pilot_variance)
  double gpu_calibration_ns = 0, cpu_calibration_ns = 0;
  double row_light_seconds = 0;  // the probe's (probe_row_light_seconds); 0 without a GPU
};

// `seconds`: what is left of the budget. ctx may be null (then the path tracer).
BudgetPlan plan_budget(Renderer& renderer, Context* ctx, const Scene& scene, const RenderSettings& base,
                       double seconds);

// The probe (budget_model.h): a tiny VSL render of base's scene settings
// that builds the pipelines a pass uses; returns its host seconds in rows
// per (row, light) evaluated (0 where it has no rows or no lights).
double probe_row_light_seconds(Renderer& renderer, const RenderSettings& base);

// The relative variance of one pass, var / (r^2 + 0.01) averaged over pixels
// and channels (relMSE's form), from independent one-pass images: var per
// pixel from the passes, r^2 from their mean over the pixels around (3x3,
// up to 7x7 where noisy), less that mean's own variance.
double relative_pass_variance(const std::vector<Image>& passes);

// The VSL pilot's P: relative_pass_variance of `passes` independent VSL
// renders of budget_model's pilot settings (about kVslPilotPixels, base's
// aspect and scene settings), seeded apart from base's own passes.
double vsl_pilot_variance(Renderer& renderer, const RenderSettings& base, int passes);
// Its renders.
std::vector<Image> vsl_pilot_images(Renderer& renderer, const RenderSettings& base, int passes);

// One line for stderr: the choice and every candidate's prediction.
std::string describe(const BudgetPlan& plan);

}  // namespace vsl
