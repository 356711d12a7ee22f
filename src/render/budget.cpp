#include "render/budget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <thread>

#include "core/cpu_calibration.h"
#include "core/error.h"
#include "gpu/calibration.h"
#include "render/budget_model.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

constexpr int kPilotPasses = 16;  // at 1/16 of the pixels: one full pass's paths
constexpr int kUnbounded = 1 << 20;  // passes: the time limit stops the run

double vsl_pass_seconds(const budget_model::VslPass& v, double pixels, double triangles, double threads, double gpu_ns,
                        double cpu_ns, double row_light_seconds) {
  using namespace budget_model;
  const double gpu = kGpuFixed + v.gpu_per_pixel_column * pixels * v.cols +
                     (kGpuPerColumn + kGpuPerColumnView * std::pow(std::max(triangles, 1.0), kTriangleExponent)) * v.cols;
  return 1e-9 * (gpu_ns * gpu + cpu_ns * kCpuFixed / threads) +
         v.row_scale * row_light_seconds * double(v.rows) * double(v.lights);
}

// One independent pass of a pilot: base's scene settings, one sample, no
// time limit or checkpoints, quiet (the caller sets the seed).
RenderSettings pilot_pass(const RenderSettings& base, Method method, int width, int height) {
  RenderSettings p = base;
  p.method = method;
  p.width = width, p.height = height;
  p.spp = 1;
  p.time_limit = 0.0, p.checkpoint = 0;
  p.quiet = true;
  return p;
}

}  // namespace

double probe_row_light_seconds(Renderer& renderer, const RenderSettings& base) {
  using namespace budget_model;
  RenderSettings p = pilot_pass(base, Method::Vsl, kProbeSide, kProbeSide);
  p.lights = kProbeLights, p.rows = kProbeRows, p.cols = kProbeCols;
  renderer.precompile_columns(p);  // not beside the rows it times
  const RenderStats st = renderer.render(p).stats;
  const double rows = st.host_time("rows");
  // No rows or no lights (a scene without emitters): its rows cost nothing.
  if (st.rows == 0 || st.virtual_lights == 0) return 0.0;
  return rows / (double(st.rows) * double(st.virtual_lights));
}

std::vector<Image> vsl_pilot_images(Renderer& renderer, const RenderSettings& base, int passes) {
  using namespace budget_model;
  const double aspect = double(base.width) / double(base.height);
  RenderSettings p =
      pilot_pass(base, Method::Vsl, std::clamp(int(std::lround(std::sqrt(kVslPilotPixels * aspect))), 1, base.width),
                 std::clamp(int(std::lround(std::sqrt(kVslPilotPixels / aspect))), 1, base.height));
  p.lights = kVslPilotLights, p.rows = kVslPilotRows, p.cols = kVslPilotCols;
  p.light_shadow_resolution = kVslPilotShadowRes;
  std::vector<Image> images;
  for (int k = 0; k < passes; ++k) {
    p.seed = base.seed + 104729u * std::uint64_t(k + 1);
    images.push_back(renderer.render(p).image);
  }
  return images;
}

double vsl_pilot_variance(Renderer& renderer, const RenderSettings& base, int passes) {
  return relative_pass_variance(vsl_pilot_images(renderer, base, passes));
}

double relative_pass_variance(const std::vector<Image>& passes) {
  const int W = passes[0].width, H = passes[0].height;
  const std::size_t n = passes.size(), px = std::size_t(W) * H;
  std::vector<double> mean(px * 3, 0.0), var(px * 3, 0.0);
  for (std::size_t i = 0; i < px * 3; ++i) {
    const std::size_t at = 4 * (i / 3) + i % 3;
    double m = 0.0, m2 = 0.0;
    for (const Image& p : passes) {
      const double v = p.rgba[at];
      m += v, m2 += v * v;
    }
    m /= double(n);
    mean[i] = m;
    var[i] = std::max(0.0, (m2 - double(n) * m * m) / double(n - 1));
  }
  double sum = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) {
        // r^2: the mean over the pixels around, less its own variance (the
        // squared mean of noisy samples overstates r^2), over a box grown
        // until that estimate's noise biases 1 / (r^2 + 0.01) by < 5 %.
        // From 16 hall passes: 0.67x the true relMSE with a plain 3x3 mean,
        // 0.88x debiased, 0.98x with the box grown (budget_test.cpp).
        double r2 = 0.0;
        for (int rad = 1; rad <= 3; ++rad) {
          double r = 0.0, noise = 0.0;
          int k = 0;
          for (int dy = -rad; dy <= rad; ++dy)
            for (int dx = -rad; dx <= rad; ++dx) {
              const int xx = x + dx, yy = y + dy;
              if (xx < 0 || yy < 0 || xx >= W || yy >= H) continue;
              const std::size_t j = 3 * (std::size_t(yy) * W + xx) + c;
              r += mean[j], noise += var[j], ++k;
            }
          r /= k;
          const double s2 = noise / (double(n) * k * k);  // the variance of r
          r2 = std::max(0.0, r * r - s2);
          const double d = r2 + 0.01;
          if ((4.0 * r2 * s2 + 2.0 * s2 * s2) / (d * d) < 0.05) break;
        }
        sum += var[3 * (std::size_t(y) * W + x) + c] / (r2 + 0.01);
      }
  return sum / double(3 * px);
}

BudgetPlan plan_budget(Renderer& renderer, Context* ctx, const Scene& scene, const RenderSettings& base,
                       double seconds) {
  const auto t0 = Clock::now();
  BudgetPlan plan;
  // The machine's units first: right after a parallel pilot, TBB's workers
  // still spin and the single-threaded CPU sample measured up to 2.7x slow.
  plan.cpu_calibration_ns = run_cpu_calibration().ns_per_sample;
  if (ctx) plan.gpu_calibration_ns = calibrate(*ctx).ns_per_sample;
  plan.calibration_seconds = since(t0);
  // The path tracer's pilot: independent one-pass images at a quarter of the
  // resolution per side; the first also builds the BVH, so it is not timed.
  const auto t_pilot = Clock::now();
  // At least 16 pixels a side: at 32x32 an 8x8 pilot's V and pass time
  // flipped the hall's 2 s choice between pt and VSL from run to run.
  RenderSettings pilot = pilot_pass(base, Method::Pt, std::max(std::min(16, base.width), base.width / 4),
                                    std::max(std::min(16, base.height), base.height / 4));
  std::vector<Image> passes;
  std::vector<double> times;
  for (int k = 0; k < kPilotPasses; ++k) {
    pilot.seed = base.seed + 7919u * std::uint64_t(k + 1);
    const auto t = Clock::now();
    passes.push_back(renderer.render(pilot).image);
    if (k > 0) times.push_back(since(t));
  }
  std::sort(times.begin(), times.end());
  const double pixels = double(base.width) * base.height;
  const double pt_pass = times[times.size() / 2] * pixels / (double(pilot.width) * pilot.height);
  plan.pt_pass_variance = relative_pass_variance(passes);
  plan.pt_pilot_seconds = since(t_pilot);

  if (ctx) {
    const auto t_probe = Clock::now();
    // The probe: a tiny VSL render that compiles the pipelines a first pass
    // would, so that the model's steady-state pass time holds from the first
    // pass on, and times the scene's rows.
    plan.row_light_seconds = probe_row_light_seconds(renderer, base);
    plan.probe_seconds = since(t_probe);
    // The VSL pilot, where the budget affords it (after the probe, so that
    // it does not pay for compiling).
    if (seconds >= budget_model::kVslPilotMinSeconds) {
      const auto t_vsl = Clock::now();
      plan.vsl_pilot_passes = budget_model::kVslPilotPasses;
      plan.vsl_pass_variance = vsl_pilot_variance(renderer, base, plan.vsl_pilot_passes);
      plan.vsl_pilot_seconds = since(t_vsl);
    }
  }
  plan.pilot_seconds = since(t0);
  const double left = seconds - plan.pilot_seconds;
  if (left <= 0.0)
    fail("--budget: planning took ", std::round(plan.pilot_seconds * 100.0) / 100.0, " s of the ",
         std::round(seconds * 100.0) / 100.0, " s it had; give more time");

  // margin: what a pass is planned to take, in predicted passes; planned
  // at its prediction, a choice of two passes ran one and lost to a single
  // pass of four times the lights. Later passes are dropped when the last
  // one ran long (time_limit_fits), and added when they ran short.
  // single: the margin of a plan of one pass, which cannot stop early if it
  // runs long: the most a pass measured over its prediction at 32x32 and
  // 128x128 in the fit, 1.44x and 1.35x (docs/budget-model.md). 1.6, from
  // before the probe timed the rows, left the hall at 2 s to the path
  // tracer (20x the error of one 1,000-light pass) when its probe ran slow.
  // setup: what the first pass costs more than the others.
  auto add = [&](std::string name, RenderSettings s, double pass_seconds, double setup, double relmse_one_pass,
                 double exponent, double margin, double single) {
    BudgetCandidate c;
    c.name = std::move(name);
    s.spp = kUnbounded;
    s.time_limit = left;
    s.time_limit_fits = true;
    s.first_pass_setup = setup;
    c.settings = s;
    c.pass_seconds = pass_seconds;
    c.first_pass_setup = setup;
    c.pass_margin = margin;
    c.single_margin = single;
    c.passes = left >= single * pass_seconds + setup ? std::floor((left - setup) / (margin * pass_seconds)) : 0.0;
    c.relmse = c.passes >= 1.0 ? relmse_one_pass * std::pow(c.passes, exponent) : std::numeric_limits<double>::infinity();
    plan.candidates.push_back(c);
  };
  RenderSettings pt = base;
  pt.method = Method::Pt;
  add("pt", pt, pt_pass, 0.0, plan.pt_pass_variance, -1.0, 1.0, 1.0);  // timed by its pilot
  if (ctx && plan.gpu_calibration_ns > 0.0) {
    const double threads = std::max(1u, std::thread::hardware_concurrency());
    // A pilot whose renders agree exactly (or not finite) has measured no
    // variance to scale: the V model then.
    const bool use_vsl_pilot =
        plan.vsl_pilot_passes > 0 && plan.vsl_pass_variance > 0.0 && std::isfinite(plan.vsl_pass_variance);
    for (const budget_model::VslPass& v : budget_model::kVslPasses) {
      RenderSettings s = base;
      s.method = Method::VslProgressive;
      s.lights = v.lights, s.rows = v.rows, s.cols = v.cols;
      add(cat("vsl-progressive (", v.lights, " lights, ", v.rows, " rows, ", v.cols, " columns per pass)"), s,
          vsl_pass_seconds(v, pixels, double(scene.triangle_count()), threads, plan.gpu_calibration_ns,
                           plan.cpu_calibration_ns, plan.row_light_seconds),
          1e-9 * plan.gpu_calibration_ns * budget_model::kFirstPassSetup,
          use_vsl_pilot ? v.relmse_pilot_scale * plan.vsl_pass_variance
                        : v.relmse_scale * std::pow(plan.pt_pass_variance, budget_model::kPtVarianceExponent),
          budget_model::kPassExponent, 1.3, 1.45);
    }
  }
  for (std::size_t i = 1; i < plan.candidates.size(); ++i)
    if (plan.candidates[i].relmse < plan.candidates[std::size_t(plan.chosen)].relmse) plan.chosen = int(i);
  plan.settings = plan.candidates[std::size_t(plan.chosen)].settings;
  return plan;
}

std::string describe(const BudgetPlan& plan) {
  auto one = [](const BudgetCandidate& c) {
    char buf[160];
    if (std::isfinite(c.relmse))
      std::snprintf(buf, sizeof buf, "%.3g s per pass, %.0f passes, relMSE %.3g", c.pass_seconds, c.passes, c.relmse);
    else
      std::snprintf(buf, sizeof buf, "%.3g s per pass, not one fits", c.pass_seconds);
    return std::string(buf);
  };
  const BudgetCandidate& c = plan.candidates[std::size_t(plan.chosen)];
  std::string s = cat("budget: ", c.name, ": ", one(c), " predicted (");
  bool first = true;
  for (std::size_t i = 0; i < plan.candidates.size(); ++i) {
    if (int(i) == plan.chosen) continue;
    s += cat(first ? "" : "; ", plan.candidates[i].name, ": ", one(plan.candidates[i]));
    first = false;
  }
  return s + ")";
}

}  // namespace vsl
