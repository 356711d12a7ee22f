// Consistent progressive VSL (render/progressive.h): the radius schedule,
// alpha = 1 as the mean of independent VSL renders, and the running mean's
// error against a converged path tracer falling past the plain VSL's floor.
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "core/metrics.h"
#include "core/running_mean.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/progressive.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

// Least-squares slope of log(y) against log(x).
double log_slope(const std::vector<std::pair<double, double>>& xy) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [x, y] : xy) {
    const double lx = std::log(x), ly = std::log(y);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double n = double(xy.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(ProgressiveVsl, RadiusFollowsTheSchedule) {
  for (double alpha : {0.25, 0.5, 2.0 / 3.0}) {
    EXPECT_DOUBLE_EQ(progressive_radius_factor(0, alpha), 1.0);
    for (int i = 1; i < 50; ++i) {
      const double a = progressive_radius_factor(i - 1, alpha), b = progressive_radius_factor(i, alpha);
      EXPECT_NEAR(b * b / (a * a), (i + alpha) / (i + 1.0), 1e-12);
    }
    // r_i^2 ~ i^(alpha - 1): the slope between passes 1000 and 10000.
    const double f1 = progressive_radius_factor(1000, alpha), f2 = progressive_radius_factor(10000, alpha);
    EXPECT_NEAR(std::log(f2 * f2 / (f1 * f1)) / std::log(10.0), alpha - 1.0, 1e-3);
  }
  EXPECT_DOUBLE_EQ(progressive_radius_factor(1000, 1.0), 1.0);
}

TEST(ProgressiveVsl, PassIsAPlainVslRender) {
  RenderSettings s;
  s.method = Method::VslProgressive;
  s.seed = 40, s.cluster_seed = 7, s.radius_scale = 3.0f, s.radius_alpha = 0.5f;
  const RenderSettings p = progressive_pass(s, 3);
  EXPECT_EQ(p.method, Method::Vsl);
  EXPECT_EQ(p.seed, 43u);
  EXPECT_EQ(p.cluster_seed, 10u);
  EXPECT_EQ(p.jitter_pass, 3);
  EXPECT_NEAR(p.radius_scale, 3.0 * std::sqrt(1.5 / 2 * 2.5 / 3 * 3.5 / 4), 1e-6);
  // Passes stratify the pixel: their G-buffer positions differ, and do not
  // depend on the seed.
  const glm::vec2 j0 = gbuffer_jitter(progressive_pass(s, 0), 0), j1 = gbuffer_jitter(p, 0);
  EXPECT_GT(glm::length(j0 - j1), 1e-3f);
  RenderSettings other = s;
  other.seed = 5;
  EXPECT_EQ(gbuffer_jitter(progressive_pass(other, 3), 0), j1);
  other.pixel_centres = true;
  EXPECT_EQ(gbuffer_jitter(progressive_pass(other, 3), 0), glm::vec2(0.5f));
}

RenderSettings small_vsl() {
  RenderSettings s;
  s.method = Method::VslProgressive;
  s.width = s.height = 32;
  s.lights = 300;
  s.rows = 64;
  s.cols = 64;
  s.radius_scale = 4.0f;  // large radii: the plain VSL's bias stands above its noise
  s.quiet = true;
  return s;
}

// With alpha = 1 the radius stays: the mean of plain VSL renders with seeds
// seed + i at pass i's pixel positions, built here without progressive_pass.
TEST(ProgressiveVsl, AlphaOneIsTheMeanOfIndependentRenders) {
  const Scene scene = load_scene("cornell-glossy");
  auto ctx = test::make_test_context();
  Renderer renderer(ctx.get(), scene);
  RenderSettings s = small_vsl();
  s.width = s.height = 16;
  s.spp = 3;
  s.radius_alpha = 1.0f;
  const RenderResult prog = renderer.render(s);
  EXPECT_EQ(prog.stats.progressive.passes, 3);
  RunningMean mean;
  mean.reset(s.width, s.height);
  for (int i = 0; i < 3; ++i) {
    RenderSettings plain = s;
    plain.method = Method::Vsl;
    plain.spp = 1;
    plain.seed = s.seed + std::uint64_t(i);
    plain.cluster_seed = s.cluster_seed + std::uint64_t(i);
    plain.jitter_pass = i;
    mean.add(renderer.render(plain).image);
  }
  const Image m = mean.mean();
  double peak = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < m.rgba.size(); ++i) {
    peak = std::max(peak, double(std::abs(m.rgba[i])));
    diff = std::max(diff, double(std::abs(m.rgba[i] - prog.image.rgba[i])));
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LE(diff, 1e-6 * peak);
  // A shrinking radius is a different image.
  s.radius_alpha = 0.5f;
  const Image shrunk = renderer.render(s).image;
  double moved = 0.0;
  for (std::size_t i = 0; i < m.rgba.size(); ++i) moved = std::max(moved, double(std::abs(m.rgba[i] - shrunk.rgba[i])));
  EXPECT_GT(moved, 1e-3 * peak);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// relMSE against a converged path tracer after n passes, for n in `at`.
std::map<int, double> errors_at(Renderer& renderer, RenderSettings s, const Image& ref, int passes) {
  std::map<int, double> out;
  RenderHooks hooks;
  s.spp = passes;
  s.checkpoint = 1;
  hooks.on_checkpoint = [&](const Image& img, int n) {
    if ((n & (n - 1)) == 0 && n >= 4) out[n] = compare_images(img, ref).relmse;
  };
  renderer.render(s, hooks);
  return out;
}

// The plain VSL (alpha = 1) stops improving at its bias; the shrinking
// radius keeps the error falling past it, at a rate fitted and printed.
TEST(ProgressiveVsl, ErrorFallsPastThePlainVslFloor) {
  const Scene scene = load_scene("cornell-glossy");
  PathTracerOptions po;
  po.width = po.height = 32;
  po.spp = 8192;  // its own relMSE ~1e-4, under a tenth of what is compared
  po.seed = 7;
  po.pixel_positions = 1;  // pixel centres, as the passes below: the light, not the
                           // jitter's aliasing at the lamp's edge, is measured
  const Image ref = path_trace(scene, RayScene(scene), po).image;
  auto ctx = test::make_test_context();
  Renderer renderer(ctx.get(), scene);
  RenderSettings s = small_vsl();
  s.pixel_centres = true;
  s.radius_alpha = 1.0f;
  const std::map<int, double> plain = errors_at(renderer, s, ref, 32);
  s.radius_alpha = RenderSettings{}.radius_alpha;  // the default
  const std::map<int, double> prog = errors_at(renderer, s, ref, 64);
  std::vector<std::pair<double, double>> fit_plain, fit_prog;
  for (const auto& [n, e] : plain) fit_plain.emplace_back(n, e);
  for (const auto& [n, e] : prog) fit_prog.emplace_back(n, e);
  for (const auto& [n, e] : prog)
    std::printf("passes %2d: relMSE plain %s  progressive %.5f\n", n,
                plain.count(n) ? std::to_string(plain.at(n)).c_str() : "   -    ", e);
  const double k_plain = log_slope(fit_plain), k_prog = log_slope(fit_prog);
  std::printf("fitted relMSE ~ passes^k: plain k = %.3f (passes 4-32), progressive (alpha %.3f) k = %.3f (4-64)\n",
              k_plain, s.radius_alpha, k_prog);
  ASSERT_EQ(prog.size(), 5u);
  ASSERT_EQ(plain.size(), 4u);
  EXPECT_LT(prog.at(16), prog.at(4));
  EXPECT_LT(prog.at(64), prog.at(16));
  EXPECT_LT(prog.at(64), 0.6 * plain.at(32));  // past the plain floor (measured 0.40x at alpha 2/3)
  EXPECT_LT(k_prog, -0.15);
  EXPECT_GT(k_plain, k_prog + 0.1);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
