// The shadow-map pool (render/shadow_maps.h): which leases reuse an image,
// and that a reused image changes nothing in a render.
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render/shadow_maps.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

TEST(ShadowMaps, ReuseTheLastImageThatFits) {
  auto ctx = test::make_test_context();
  VkImage first = VK_NULL_HANDLE;
  {
    ShadowMaps a = acquire_shadow_maps(*ctx, 64, 10);
    first = a->handle();
    EXPECT_EQ(a->desc().layers, 10u);
    EXPECT_EQ(a->desc().format, VK_FORMAT_D32_SFLOAT);
    // A second lease while the first is held gets its own image.
    ShadowMaps b = acquire_shadow_maps(*ctx, 64, 10);
    EXPECT_NE(b->handle(), first);
  }
  {
    // a went back last (b, before it, was freed): its 10 layers serve 6.
    ShadowMaps c = acquire_shadow_maps(*ctx, 64, 6);
    EXPECT_EQ(c->handle(), first);
    EXPECT_EQ(c->desc().layers, 10u);
  }
  {
    ShadowMaps d = acquire_shadow_maps(*ctx, 64, 4);  // 10 layers hold more than twice 4
    EXPECT_EQ(d->desc().layers, 4u);
  }
  {
    ShadowMaps e = acquire_shadow_maps(*ctx, 64, 5);  // more than the 4 it holds
    EXPECT_EQ(e->desc().layers, 5u);
  }
  {
    ShadowMaps f = acquire_shadow_maps(*ctx, 32, 5);  // another resolution
    EXPECT_EQ(f->desc().width, 32u);
    EXPECT_EQ(f->desc().height, 32u);
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

TEST(ShadowMaps, AReusedLargerImageGivesTheFreshImage) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s;
  s.quiet = true;
  s.lights = 1500;
  s.rows = 32;
  s.cols = 24;
  s.width = s.height = 24;
  RenderSettings more = s;
  more.cols = 40;  // 200 hemicube faces: its image serves the 120 of s
  auto used = test::make_test_context();
  Renderer renderer(used.get(), scene);
  renderer.render(more);
  const RenderResult kept = renderer.render(s);
  auto fresh_ctx = test::make_test_context();
  const RenderResult fresh = render(*fresh_ctx, scene, s);
  EXPECT_EQ(kept.stats.shadow_maps, fresh.stats.shadow_maps);
  EXPECT_TRUE(kept.image.rgba == fresh.image.rgba);
  EXPECT_EQ(used->validation_messages(), 0);
  EXPECT_EQ(fresh_ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
