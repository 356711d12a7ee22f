// The column pass in its two forms (a compute pass adding into a storage
// image, a full-screen fragment pass blending into an attachment) shades
// the same sums: the same image within float rounding. Its per-tile light
// culling (render/light_cull.h) leaves out only pairs that add nothing, and
// its cone-only loop gives what the full one would.
#include <gtest/gtest.h>

#include <cmath>

#include "gpu/fullscreen_pass.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "support/adversarial_scenes.h"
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

// Culling on and off: the same image, on scenes built to break the facing
// rules (a sun through a window, a thin shelf lit on one face, a surface
// seen from behind, lights on the receivers' own planes), both passes, VSL
// and VPL, a --crop window not on the tile grid; and it culls something.
TEST(Columns, LightCullingLeavesTheImage) {
  auto ctx = test::make_test_context();
  struct Case {
    const char* name;
    Scene scene;
  };
  std::vector<Case> cases;
  cases.push_back({"cornell-glossy", load_scene("cornell-glossy")});
  cases.push_back({"sun room", test::sun_room_scene()});
  cases.push_back({"thin shelf", test::thin_shelf_scene(true)});
  cases.push_back({"backface", test::backface_scene()});
  for (const Case& c : cases)
    for (Method m : {Method::Vsl, Method::Vpl})
      for (ColumnsPass pass : {ColumnsPass::Compute, ColumnsPass::Raster}) {
        if (pass == ColumnsPass::Raster && !FullscreenPass::supported(*ctx)) continue;
        RenderSettings s;
        s.quiet = true;
        s.method = m;
        s.columns_pass = pass;
        s.width = 44;
        s.height = 36;
        s.crop[0] = 0.1, s.crop[1] = 0.9, s.crop[2] = 0.05, s.crop[3] = 0.8;
        s.lights = 1500;
        s.rows = 48;
        s.cols = 60;
        s.shadow_memory = std::size_t(6) * 8 * 256 * 256 * 4;  // several batches
        const RenderResult on = render(*ctx, c.scene, s);
        s.light_cull = false;
        const RenderResult off = render(*ctx, c.scene, s);
        EXPECT_EQ(off.stats.tile_light_pairs_kept, off.stats.tile_light_pairs);
        ASSERT_GT(on.stats.tile_light_pairs, 0u);
        ASSERT_EQ(on.image.rgba.size(), off.image.rgba.size());
        double worst = 0.0, sum = 0.0;
        for (std::size_t i = 0; i < on.image.rgba.size(); ++i) {
          const double a = on.image.rgba[i], b = off.image.rgba[i];
          worst = std::max(worst, std::abs(a - b) / std::max(std::abs(b), 1e-6));
          sum += b;
        }
        const std::string what = std::string(c.name) + " " + method_name(m) + (pass == ColumnsPass::Raster ? " raster" : " compute");
        EXPECT_GT(sum, 0.0) << what;
        EXPECT_LT(worst, 1e-6) << what;
        if (std::string(c.name) == "cornell-glossy") {
          EXPECT_LT(double(on.stats.tile_light_pairs_kept), 0.9 * double(on.stats.tile_light_pairs)) << what;
          // Both of the shading loops ran: the VSL's cone-only one and the full one.
          if (m == Method::Vsl) {
            EXPECT_GT(on.stats.tile_light_pairs_cone_only, 0u) << what;
            EXPECT_LT(on.stats.tile_light_pairs_cone_only, on.stats.tile_light_pairs_kept) << what;
          }
        }
        // Only the VSL has a cone-only path, and culling off sends every pair the full way.
        if (m != Method::Vsl) {
          EXPECT_EQ(on.stats.tile_light_pairs_cone_only, 0u) << what;
        }
        EXPECT_EQ(off.stats.tile_light_pairs_cone_only, 0u) << what;
      }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
