// The column pass in its two forms (a compute pass adding into a storage
// image, a full-screen fragment pass blending into an attachment) shades
// the same sums: the same image within float rounding.
#include <gtest/gtest.h>

#include <cmath>

#include "gpu/fullscreen_pass.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

TEST(Columns, RasterAndComputePassesAgree) {
  auto ctx = test::make_test_context();
  if (!FullscreenPass::supported(*ctx)) GTEST_SKIP() << "no RGBA32F blending on this device";
  const Scene scene = load_scene("cornell-glossy");
  for (Method m : {Method::Vsl, Method::VplClamped}) {
    RenderSettings s;
    s.quiet = true;
    s.method = m;
    s.width = 40;
    s.height = 32;  // not square, not a multiple of the compute pass's 8x8 groups
    s.spp = 2;
    s.lights = 1500;
    s.rows = 48;
    s.cols = 40;
    s.shadow_memory = std::size_t(6) * 8 * 256 * 256 * 4;  // several batches: blending across passes
    s.columns_pass = ColumnsPass::Compute;
    const RenderResult compute = render(*ctx, scene, s);
    s.columns_pass = ColumnsPass::Raster;
    const RenderResult raster = render(*ctx, scene, s);
    ASSERT_GT(raster.stats.batches, 1);
    double worst = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < compute.image.rgba.size(); ++i) {
      const double a = compute.image.rgba[i], b = raster.image.rgba[i];
      worst = std::max(worst, std::abs(a - b) / std::max(std::abs(a), 1e-6));
      sum += a;
    }
    EXPECT_GT(sum, 0.0);
    EXPECT_LT(worst, 1e-5) << method_name(m);
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
