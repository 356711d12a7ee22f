// The reference path tracer against known answers: the furnace, analytic
// direct light, the 1/sqrt(spp) convergence rate, determinism.
#include <cmath>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "analytic_scenes.h"
#include "host/path_tracer.h"
#include "scene/camera.h"

using namespace vsl;

namespace {

PathTraceResult trace(const Scene& s, int w, int h, int spp, std::uint64_t seed = 1, bool indirect = false) {
  RayScene rays(s);
  PathTracerOptions o;
  o.width = w;
  o.height = h;
  o.spp = spp;
  o.seed = seed;
  o.indirect_only = indirect;
  return path_trace(s, rays, o);
}

double mean_channel(const Image& img, int c) {
  double sum = 0.0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) sum += img.at(x, y)[c];
  return sum / (double(img.width) * img.height);
}

double rmse_to(const Image& img, double value) {
  double s = 0.0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) s += (img.at(x, y)[c] - value) * (img.at(x, y)[c] - value);
  return std::sqrt(s / (3.0 * img.width * img.height));
}

}  // namespace

// Radiance is exactly 1 inside the furnace; every pixel is an estimate of it.
TEST(PathTracer, FurnaceIsOne) {
  const Scene s = test::furnace_scene();
  const PathTraceResult r = trace(s, 24, 24, 32);
  EXPECT_EQ(r.image.count_nonfinite(), 0u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_channel(r.image, c), 1.0, 0.025);
  // Light reflected at least twice before the first hit: a^2 e / (1 - a) = 0.25.
  const PathTraceResult ind = trace(s, 24, 24, 32, 1, true);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean_channel(ind.image, c), 0.25, 0.01);
}

// A point light over a Lambert plane: L = (a / pi) I cos(theta) / d^2, with
// nothing else in the scene, exactly (NEE of a delta light is deterministic).
TEST(PathTracer, MatchesAnalyticDirectLight) {
  const glm::vec3 light(0.2f, -0.1f, 1.2f);
  const float albedo = 0.6f, intensity = 3.0f;
  const Scene s = test::lit_plane_scene(albedo, intensity, light);
  const int W = 40, H = 32;
  const PathTraceResult r = trace(s, W, H, 1);
  int checked = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      glm::vec3 o, d;
      camera_ray(s.cameras[0], W, H, px + 0.5f, py + 0.5f, o, d);
      if (d.z >= 0.0f) continue;
      const glm::vec3 x = o - d * (o.z / d.z);
      if (std::abs(x.x) > 1.9f || std::abs(x.y) > 1.9f) continue;
      const glm::vec3 to = light - x;
      const float expect = albedo / 3.14159265f * intensity * (to.z / glm::length(to)) / glm::dot(to, to);
      EXPECT_NEAR(r.image.at(px, py)[0], expect, 1e-4f * expect) << px << "," << py;
      ++checked;
    }
  EXPECT_GT(checked, 800);
}

// Monte Carlo error falls as 1/sqrt(spp): against the furnace's exact
// answer, 4x the samples halves the RMSE.
TEST(PathTracer, ErrorFallsAsOneOverSqrtSpp) {
  const Scene s = test::furnace_scene();
  const double e4 = rmse_to(trace(s, 32, 32, 4, 7).image, 1.0);
  const double e16 = rmse_to(trace(s, 32, 32, 16, 7).image, 1.0);
  const double e64 = rmse_to(trace(s, 32, 32, 64, 7).image, 1.0);
  EXPECT_NEAR(e4 / e16, 2.0, 0.3);
  EXPECT_NEAR(e16 / e64, 2.0, 0.3);
}

// Deterministic for a seed, whatever the thread count; another seed differs.
TEST(PathTracer, DeterministicAcrossThreadCounts) {
  const Scene s = test::furnace_scene(0.5f, 0.5f, 2);
  const Image a = trace(s, 16, 16, 4, 3).image;
  Image b;
  tbb::task_arena one(1);
  one.execute([&] { b = trace(s, 16, 16, 4, 3).image; });
  EXPECT_EQ(a.rgba, b.rgba);
  const Image c = trace(s, 16, 16, 4, 4).image;
  EXPECT_NE(a.rgba, c.rgba);
}

// Time limits and checkpoints: the budget stops it, every K passes it reports.
TEST(PathTracer, TimeLimitAndCheckpoints) {
  const Scene s = test::furnace_scene(0.5f, 0.5f, 2);
  RayScene rays(s);
  PathTracerOptions o;
  o.width = o.height = 16;
  o.spp = 1000000;
  o.time_limit = 0.2;
  o.checkpoint = 2;
  int checkpoints = 0, last = 0;
  o.on_checkpoint = [&](const Image& img, int passes) {
    ++checkpoints;
    EXPECT_EQ(passes % 2, 0);
    EXPECT_EQ(img.count_nonfinite(), 0u);
    last = passes;
  };
  const PathTraceResult r = path_trace(s, rays, o);
  EXPECT_LT(r.passes, 1000000);
  EXPECT_GE(r.passes, 1);
  EXPECT_EQ(checkpoints, r.passes / 2);
  if (checkpoints) {
    EXPECT_EQ(last, 2 * checkpoints);
  }
  std::atomic<bool> stop{true};
  o.stop = &stop;
  EXPECT_EQ(path_trace(s, rays, o).passes, 0);
}
