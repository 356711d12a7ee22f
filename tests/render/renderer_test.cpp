// The stateful Renderer: what it keeps between renders changes nothing in
// the images, whatever order of methods, resolutions and settings.
#include <gtest/gtest.h>

#include "core/error.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/path_tracer_settings.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "support/gpu.h"

namespace vsl {
namespace {

bool same(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height && a.rgba == b.rgba; }

TEST(Renderer, KeptResourcesGiveTheOneShotImages) {
  auto ctx = test::make_test_context();
  const Scene scene = load_scene("cornell-glossy");
  Renderer renderer(ctx.get(), scene);
  RenderSettings s;
  s.quiet = true;
  s.lights = 1500;
  s.rows = 32;
  s.cols = 32;
  s.width = s.height = 24;
  RenderSettings wide = s;
  wide.width = 40;
  RenderSettings direct = s;
  direct.method = Method::Direct;
  RenderSettings full_shadows = s;
  full_shadows.shadow_simplify = 0.0f;
  // Interleaved: two resolutions, two methods, a GPU-scene change, then back.
  for (const RenderSettings* x : {&s, &wide, &direct, &s, &full_shadows, &wide, &s}) {
    const Image kept = renderer.render(*x).image;
    const Image fresh = render(*ctx, scene, *x).image;
    EXPECT_TRUE(same(kept, fresh)) << method_name(x->method) << " " << x->width << "x" << x->height
                                   << " simplify " << x->shadow_simplify;
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

TEST(Renderer, PathTracesWithoutADevice) {
  const Scene scene = load_scene("cornell");
  Renderer renderer(nullptr, scene);
  RenderSettings s;
  s.method = Method::Pt;
  s.width = s.height = 16;
  s.spp = 2;
  const RenderResult r = renderer.render(s);
  EXPECT_EQ(r.stats.path_tracer.passes, 2);
  const RayScene rays(scene);
  EXPECT_TRUE(same(r.image, path_trace(scene, rays, path_tracer_options(s)).image));
  s.method = Method::Vsl;
  try {
    renderer.render(s);
    FAIL() << "a GPU method rendered without a device";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs a Vulkan device"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vsl
