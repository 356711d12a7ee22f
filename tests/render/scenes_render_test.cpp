// Small renders of the procedural shipped scenes, checking what each is for:
// tableau and hall are lit only by a bounce (the camera sees nothing the spot
// lights directly, yet the image is bright, and the VSL render agrees with the
// path tracer on its brightness); the furnace reads 1 everywhere.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "host/path_tracer.h"
#include "render/path_tracer_settings.h"
#include "render/many_light.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "support/gpu.h"
#include "support/render_as.h"
#include "support/estimators.h"
#include "support/image_stats.h"

using namespace vsl;

namespace {

using vsl::test::mean_rgb;
using vsl::test::max_rgb;



bool shipped(const char* name) {
  return std::filesystem::exists(std::filesystem::path(VSL_ASSET_DIR) / (std::string(name) + ".gltf"));
}

Image path_traced(const Scene& scene, int size, int spp) {
  const RayScene rays(scene);
  PathTracerOptions o;
  o.width = o.height = size;
  o.spp = spp;
  o.seed = 5;
  return path_trace(scene, rays, o).image;
}

class BounceLitScene : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(BounceLitScene, CameraSeesOnlyBouncedLight) {
  if (!shipped(GetParam())) GTEST_SKIP() << GetParam() << ".gltf not shipped";
  const Scene scene = load_scene(GetParam());
  auto ctx = test::make_test_context();
  RenderSettings s;
  s.width = s.height = 24;
  s.quiet = true;
  s.shadow_resolution = 128;
  s.light_shadow_resolution = 64;
  s.lights = 3000;

  // Direct light only: the spot's cone lands outside the view, so every pixel is black.
  const RenderResult direct = test::render_as(*ctx, scene, s, Method::Direct);
  EXPECT_EQ(direct.image.count_nonfinite(), 0u);
  EXPECT_EQ(max_rgb(direct.image), 0.0f);

  const RenderResult vsl = render(*ctx, scene, s);
  EXPECT_EQ(vsl.image.count_nonfinite(), 0u);
  const double lit = mean_rgb(vsl.image);
  EXPECT_GT(lit, 0.05) << "the bounce lights the view";
  EXPECT_LT(lit, 1.0) << "exposure 0 should not blow out";

  const double reference = mean_rgb(path_traced(scene, 16, 256));
  std::printf("%s: VSL mean %.4f, path tracer %.4f\n", GetParam(), lit, reference);
  EXPECT_NEAR(lit / reference, 1.0, 0.3);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BounceLitScene, ::testing::Values("tableau", "hall"),
                         [](const auto& info) { return std::string(info.param); });

// pbrt's furnace: albedo 0.5, emission 0.5, so radiance is 1 everywhere.
TEST(FurnaceScene, ReadsOneEverywhere) {
  if (!shipped("furnace")) GTEST_SKIP() << "furnace.gltf not shipped";
  const Scene scene = load_scene("furnace");

  const Image pt = path_traced(scene, 8, 64);
  EXPECT_NEAR(mean_rgb(pt), 1.0, 0.03);

  auto ctx = test::make_test_context();
  RenderSettings s;
  s.width = s.height = 16;
  s.quiet = true;
  s.lights = 8000;
  s.cols = 0;
  s.light_shadow_resolution = 32;
  const Image img = render(*ctx, scene, s).image;
  EXPECT_EQ(img.count_nonfinite(), 0u);
  std::printf("furnace: VSL mean %.4f, path tracer %.4f\n", mean_rgb(img), mean_rgb(pt));
  EXPECT_NEAR(mean_rgb(img), 1.0, 0.05);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// One --max-depth for every method (issue 12, finding 8): with paths of at
// most D scattering events the furnace reads e (1 + a + ... + a^D), 0.75 for
// D = 1 and 0.875 for D = 2, from the path tracer and from brute-force VPLs
// alike (the light tracer used to stop at 8 bounces whatever the path
// tracer's depth).
TEST(FurnaceScene, MaxDepthIsOneLimitForEveryMethod) {
  if (!shipped("furnace")) GTEST_SKIP() << "furnace.gltf not shipped";
  const Scene scene = load_scene("furnace");
  for (int depth : {1, 2, 3}) {
    double expect = 0.0;
    for (int k = 0; k <= depth; ++k) expect += 0.5 * std::pow(0.5, k);
    RenderSettings s;
    s.width = s.height = 8;
    s.quiet = true;
    s.max_depth = depth;
    const RayScene rays(scene);
    PathTracerOptions o = path_tracer_options(s);
    o.spp = 64;
    const double pt = mean_rgb(path_trace(scene, rays, o).image);
    s.lights = 3000;
    const double vpl = mean_rgb(test::cpu_vpl_runs(scene, s, 1)[0]);
    std::printf("furnace, max depth %d: expected %.4f, path tracer %.4f, VPL %.4f\n", depth, expect, pt, vpl);
    EXPECT_NEAR(pt, expect, 0.01) << depth;
    EXPECT_NEAR(vpl, expect, 0.03) << depth;
  }
}
