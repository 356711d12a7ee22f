// The VSL renderer converges to the right answer as lights are added: the
// furnace's radiance of 1, and the path-traced reference of the glossy box.
#include <cmath>

#include <gtest/gtest.h>

#include "../host/analytic_scenes.h"
#include "core/metrics.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "support/gpu.h"
#include "support/image_stats.h"

using namespace vsl;

namespace {

using vsl::test::mean_rgb;


}  // namespace

// Inside the furnace every pixel is 1; the VSL estimate approaches it.
TEST(Convergence, VslFurnaceApproachesOne) {
  const Scene scene = test::furnace_scene(0.5f, 0.5f, 2);
  auto ctx = test::make_test_context();
  std::vector<double> err;
  for (std::uint64_t n : {1000u, 4000u, 16000u}) {
    RenderSettings s;
    s.width = s.height = 16;
    s.quiet = true;
    s.lights = n;
    s.cols = 0;
    s.light_shadow_resolution = 32;
    const Image img = render(*ctx, scene, s).image;
    EXPECT_EQ(img.count_nonfinite(), 0u);
    err.push_back(std::abs(mean_rgb(img) - 1.0));
    std::printf("furnace, %llu lights: mean %.4f\n", (unsigned long long)n, mean_rgb(img));
  }
  EXPECT_LT(err.back(), 0.05);
  EXPECT_LE(err[2], err[0] + 0.005);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Against the path tracer on the glossy box, the VSL error in the indirect
// light falls as lights grow (1k, 4k, 16k; brute force, so MRCS noise does
// not blur the trend). The reference samples the pixel centres, as the
// one-sample raster does, so the two compare pixel for pixel.
TEST(Convergence, VslErrorAgainstPathTracerFalls) {
  const Scene scene = load_scene("cornell-glossy");
  const RayScene rays(scene);
  PathTracerOptions po;
  po.width = po.height = 24;
  po.spp = 4096;
  po.seed = 11;
  po.indirect_only = true;
  po.pixel_positions = 1;
  const Image ref = path_trace(scene, rays, po).image;
  auto ctx = test::make_test_context();
  std::vector<double> err, energy;
  for (std::uint64_t n : {1000u, 4000u, 16000u}) {
    RenderSettings s;
    s.width = s.height = 24;
    s.quiet = true;
    s.lights = n;
    s.cols = 0;
    s.light_shadow_resolution = 64;
    s.indirect_only = true;
    const Image img = render(*ctx, scene, s).image;
    const Metrics m = compare_images(img, ref, 0.01);
    err.push_back(m.relmse);
    std::printf("cornell-glossy, %llu lights: relMSE %.5f, energy %.4f\n", (unsigned long long)n, m.relmse,
                m.luminance_ratio);
    energy.push_back(m.luminance_ratio);
  }
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[2], err[1]);
  // The spheres' blur loses some energy near surfaces; it shrinks with
  // the radius, so the energy kept rises toward 1 as lights are added.
  EXPECT_GT(energy[2], energy[0]);
  EXPECT_NEAR(energy[2], 1.0, 0.1);
  EXPECT_EQ(ctx->validation_messages(), 0);
}
