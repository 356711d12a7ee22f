// --budget's planning (render/budget.h): the pilot's variance estimator
// against noise of known variance, and a plan that is the argmin of its own
// predictions, with every candidate's prediction consistent.
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/metrics.h"
#include "core/random.h"
#include "gpu/calibration.h"
#include "render/budget.h"
#include "render/budget_model.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

// Images of value r plus Gaussian noise of sigma: var / (r^2 + 0.01) is
// sigma^2 / (r^2 + 0.01), within the estimate's sampling error.
TEST(Budget, PassVarianceMatchesKnownNoise) {
  // The last is noisy enough that r^2 + 0.01 from the 3x3 pixels' mean,
  // uncorrected, is 0.027 for 0.02 (the estimate 0.74x), and debiased but
  // not widened, 1.35x from its noise.
  for (const auto& [r, sigma] : {std::pair{1.0f, 0.3f}, std::pair{0.2f, 0.5f}, std::pair{0.1f, 1.0f}}) {
    Pcg32 rng(5, 3);
    std::vector<Image> passes;
    for (int k = 0; k < 16; ++k) {
      Image img(48, 48);
      for (std::size_t i = 0; i < img.rgba.size(); ++i) {
        const float u1 = std::max(rng.uniform(), 1e-7f), u2 = rng.uniform();
        const float g = std::sqrt(-2.0f * std::log(u1)) * std::cos(6.2831853f * u2);
        img.rgba[i] = i % 4 == 3 ? 1.0f : r + sigma * g;
      }
      passes.push_back(img);
    }
    const double expected = double(sigma) * sigma / (double(r) * r + 0.01);
    EXPECT_NEAR(relative_pass_variance(passes), expected, (sigma < 1.0f ? 0.08 : 0.2) * expected) << r << " " << sigma;
  }
}

// On a heavy-tailed scene, as the pilot sees it: 16 one-pass 32x32 images
// of the hall, whose fireflies also inflate their own pixels' means. The
// truth: the mean relMSE of 64 passes against an 8,192-pass reference.
// The estimator before the r^2 correction gave 0.67x here (4 groups of 16).
TEST(Budget, PassVarianceOfAHeavyTailedScene) {
  const Scene scene = load_scene("hall");
  Renderer renderer(nullptr, scene);
  RenderSettings s;
  s.method = Method::Pt;
  s.width = s.height = 32;
  s.pixel_centres = true;
  s.quiet = true;
  s.spp = 8192;
  s.seed = 99;
  const Image ref = renderer.render(s).image;
  s.spp = 1;
  std::vector<Image> passes;
  double truth = 0.0;
  for (int k = 1; k <= 64; ++k) {
    s.seed = 7919u * std::uint64_t(k);
    passes.push_back(renderer.render(s).image);
    truth += compare_images(passes.back(), ref).relmse / 64.0;
  }
  double estimate = 0.0;
  for (int g = 0; g < 4; ++g)
    estimate += relative_pass_variance({passes.begin() + 16 * g, passes.begin() + 16 * (g + 1)}) / 4.0;
  std::printf("hall 32x32: one pass's relMSE %.2f, the pilot's estimate from 16 passes %.2f (%.2fx)\n", truth,
              estimate, estimate / truth);
  EXPECT_GT(estimate, 0.85 * truth);
  EXPECT_LT(estimate, 1.15 * truth);
}

TEST(Budget, ChoosesTheLowestPredictedError) {
  const Scene scene = load_scene("cornell-glossy");
  auto ctx = test::make_test_context();
  Renderer renderer(ctx.get(), scene);
  RenderSettings s;
  s.width = s.height = 64;
  s.quiet = true;
  // Planning takes about 0.3 s here (0.6 s sanitized), and 0.3 s more with
  // the VSL pilot, which 20 s affords and 3 s does not. Nothing is rendered
  // beyond the pilots.
  for (double seconds : {3.0, 20.0}) {
    const BudgetPlan plan = plan_budget(renderer, ctx.get(), scene, s, seconds);
    const bool vsl_pilot = seconds >= budget_model::kVslPilotMinSeconds;
    ASSERT_GE(plan.candidates.size(), 2u);
    EXPECT_GT(plan.pt_pass_variance, 0.0);
    EXPECT_GT(plan.gpu_calibration_ns, 0.0);
    EXPECT_GT(plan.cpu_calibration_ns, 0.0);
    EXPECT_GT(plan.row_light_seconds, 0.0);
    EXPECT_LT(plan.pilot_seconds, seconds);
    // Each part timed on its own, and together they cover the whole:
    // nothing in planning goes untimed (the gaps between them are microseconds).
    EXPECT_GT(plan.calibration_seconds, 0.0);
    EXPECT_GT(plan.pt_pilot_seconds, 0.0);
    EXPECT_GT(plan.probe_seconds, 0.0);
    EXPECT_EQ(plan.vsl_pilot_passes, vsl_pilot ? budget_model::kVslPilotPasses : 0);
    EXPECT_EQ(plan.vsl_pilot_seconds > 0.0, vsl_pilot);
    EXPECT_EQ(plan.vsl_pass_variance > 0.0, vsl_pilot);
    EXPECT_NEAR(plan.calibration_seconds + plan.pt_pilot_seconds + plan.probe_seconds + plan.vsl_pilot_seconds,
                plan.pilot_seconds, 1e-3);
    double best = std::numeric_limits<double>::infinity();
    for (const BudgetCandidate& c : plan.candidates) {
      EXPECT_GT(c.pass_seconds, 0.0) << c.name;
      EXPECT_GE(c.pass_margin, 1.0) << c.name;
      EXPECT_GE(c.single_margin, c.pass_margin) << c.name;
      const double left = seconds - plan.pilot_seconds;
      EXPECT_EQ(c.passes, left >= c.single_margin * c.pass_seconds + c.first_pass_setup
                              ? std::floor((left - c.first_pass_setup) / (c.pass_margin * c.pass_seconds))
                              : 0.0)
          << c.name;
      EXPECT_EQ(c.settings.first_pass_setup, c.first_pass_setup) << c.name;
      EXPECT_EQ(c.first_pass_setup > 0.0, c.settings.method != Method::Pt) << c.name;
      EXPECT_EQ(std::isfinite(c.relmse), c.passes >= 1.0) << c.name;
      EXPECT_TRUE(c.settings.time_limit_fits);
      best = std::min(best, c.relmse);
    }
    EXPECT_EQ(plan.candidates[std::size_t(plan.chosen)].relmse, best);
    EXPECT_TRUE(is_progressive(plan.settings.method));
    // The path tracer's prediction is its pilot's variance over its passes.
    const BudgetCandidate& pt = plan.candidates[0];
    EXPECT_EQ(pt.settings.method, Method::Pt);
    EXPECT_NEAR(pt.relmse, plan.pt_pass_variance / pt.passes, 1e-12);
    // Each VSL configuration's: p_c P with the VSL pilot, a_c V^b without,
    // times its passes^k.
    ASSERT_EQ(plan.candidates.size(), 1 + std::size(budget_model::kVslPasses));
    for (std::size_t i = 0; i < std::size(budget_model::kVslPasses); ++i) {
      const budget_model::VslPass& v = budget_model::kVslPasses[i];
      const BudgetCandidate& c = plan.candidates[i + 1];
      EXPECT_EQ(c.settings.lights, v.lights) << c.name;
      EXPECT_EQ(c.settings.cols, v.cols) << c.name;
      // Its rows at the probe's measured cost, beside the GPU's.
      EXPECT_GT(c.pass_seconds, v.row_scale * plan.row_light_seconds * v.rows * double(v.lights)) << c.name;
      if (!(c.passes >= 1.0)) continue;
      const double one = vsl_pilot ? v.relmse_pilot_scale * plan.vsl_pass_variance
                                   : v.relmse_scale * std::pow(plan.pt_pass_variance, budget_model::kPtVarianceExponent);
      EXPECT_NEAR(c.relmse, one * std::pow(c.passes, budget_model::kPassExponent), 1e-9 * c.relmse) << c.name;
    }
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// The VSL pilot's renders: about kVslPilotPixels in the image's aspect,
// whatever its resolution (the model's p_c were fitted at 128x128), so the
// same estimate at 128x128 and 512x512; independent of the run's own seed's
// passes, and seeded by it.
TEST(Budget, VslPilotIsTheSameAtEveryResolution) {
  const Scene scene = load_scene("cornell-glossy");
  auto ctx = test::make_test_context();
  Renderer renderer(ctx.get(), scene);
  RenderSettings s;
  s.quiet = true;
  s.width = s.height = 128;
  const std::vector<Image> a = vsl_pilot_images(renderer, s, 2);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].width, 32);
  EXPECT_EQ(a[0].height, 32);
  s.width = s.height = 512;
  const std::vector<Image> b = vsl_pilot_images(renderer, s, 2);
  EXPECT_EQ(relative_pass_variance(a), relative_pass_variance(b));
  EXPECT_GT(relative_pass_variance(a), 0.0);
  s.width = 512, s.height = 256;
  const std::vector<Image> wide = vsl_pilot_images(renderer, s, 1);
  EXPECT_EQ(wide[0].width, 45);
  EXPECT_EQ(wide[0].height, 23);
  s.width = s.height = 16;  // never above the image itself
  EXPECT_EQ(vsl_pilot_images(renderer, s, 1)[0].width, 16);
  s.width = s.height = 128;
  s.seed = 2;
  EXPECT_NE(relative_pass_variance(vsl_pilot_images(renderer, s, 2)), relative_pass_variance(a));
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// The probe's seconds per (row, light) are what a pass's rows cost: the
// rows of a 32x32 render with 300 rows take 300 x its lights times them,
// within the noise of two timings (a wide band: the lights' widths differ
// with their count, and the hall's rows cost 2.5x cornell-glossy's).
TEST(Budget, TheProbeTimesWhatAPassesRowsCost) {
  auto ctx = test::make_test_context();
  for (const char* name : {"cornell-glossy", "hall"}) {
    const Scene scene = load_scene(name);
    Renderer renderer(ctx.get(), scene);
    RenderSettings s;
    s.width = s.height = 32;
    s.quiet = true;
    const double probe = probe_row_light_seconds(renderer, s);
    s.method = Method::Vsl;
    s.lights = budget_model::kProbeLights, s.rows = 300, s.cols = 20;
    const RenderStats st = renderer.render(s).stats;
    const double per = st.host_time("rows") / (double(st.rows) * double(st.virtual_lights));
    std::printf("%s: the probe %.0f ns per (row, light), a pass's rows %.0f ns\n", name, 1e9 * probe, 1e9 * per);
    EXPECT_EQ(st.rows, 300u);
    EXPECT_GT(per, probe / 3.0) << name;
    EXPECT_LT(per, probe * 3.0) << name;
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// After a render, lavapipe's timestamps around the calibration dispatch
// came back near zero (7 us for a 40 ms dispatch); the calibration must
// still measure the dispatch.
TEST(Budget, CalibrationAfterARenderStillMeasuresTheDispatch) {
  const Scene scene = load_scene("cornell-glossy");
  auto ctx = test::make_test_context();
  const double before = run_calibration(*ctx).ns_per_sample;
  RenderSettings s;
  s.width = s.height = 32;
  s.quiet = true;
  s.lights = 500, s.rows = 50, s.cols = 50;
  render(*ctx, scene, s);
  const double after = run_calibration(*ctx).ns_per_sample;
  EXPECT_GT(after, 0.3 * before) << before << " ns before a render, " << after << " after";
  EXPECT_LT(after, 3.0 * before) << before << " ns before a render, " << after << " after";
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
