// Headless renders of the shipped scenes at small size: every pixel finite,
// the light visible at its radiance, the left wall red and the right wall
// green where the box geometry puts them, and a silent validation layer.
#include <gtest/gtest.h>

#include "scene/camera.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "support/gpu.h"
#include "support/render_as.h"

using namespace vsl;

namespace {

// The pixel that world point p projects to through the scene's camera.
glm::ivec2 pixel_of(const Scene& s, int w, int h, glm::vec3 p) {
  const glm::vec4 c = camera_view_proj(s.cameras[0], w, h, glm::vec2(0.5f)) * glm::vec4(p, 1.0f);
  return glm::ivec2(int((c.x / c.w * 0.5f + 0.5f) * w), int((c.y / c.w * 0.5f + 0.5f) * h));
}

glm::vec3 mean_around(const Image& img, glm::ivec2 c, int r) {
  glm::vec3 sum(0.0f);
  int n = 0;
  for (int y = c.y - r; y <= c.y + r; ++y)
    for (int x = c.x - r; x <= c.x + r; ++x) {
      sum += glm::vec3(img.at(x, y)[0], img.at(x, y)[1], img.at(x, y)[2]);
      ++n;
    }
  return sum / float(n);
}

class BuiltinRender : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(BuiltinRender, CornellBoxReadsRight) {
  const Scene scene = load_scene(GetParam());
  ASSERT_FALSE(scene.cameras.empty());
  ASSERT_TRUE(scene.cameras[0].from_file);
  auto ctx = test::make_test_context();
  RenderSettings s;
  s.width = 96;
  s.height = 96;
  s.area_samples = 32;
  s.shadow_resolution = 256;
  s.quiet = true;
  const RenderResult r = test::render_as(*ctx, scene, s, Method::Direct);
  EXPECT_EQ(r.image.count_nonfinite(), 0u);

  // Published data (mm, then glTF metres with x and z negated): light centre
  // (278, 548.3, 279.5); left wall x = 552..556; right wall x = 0.
  const glm::vec3 light = mean_around(r.image, pixel_of(scene, s.width, s.height, {-0.278f, 0.5483f, -0.2795f}), 1);
  EXPECT_NEAR(light.x, 17.0f, 0.2f);
  EXPECT_NEAR(light.y, 12.0f, 0.15f);
  EXPECT_NEAR(light.z, 4.0f, 0.05f);

  const glm::vec3 red = mean_around(r.image, pixel_of(scene, s.width, s.height, {-0.553f, 0.40f, -0.30f}), 1);
  EXPECT_GT(red.x, 0.0f);
  EXPECT_GT(red.x, 3.0f * red.y);
  EXPECT_GT(red.x, 3.0f * red.z);

  const glm::vec3 green = mean_around(r.image, pixel_of(scene, s.width, s.height, {-0.001f, 0.40f, -0.30f}), 1);
  EXPECT_GT(green.y, 0.0f);
  EXPECT_GT(green.y, 1.5f * green.x);
  EXPECT_GT(green.y, 2.0f * green.z);

  // The ceiling gets no direct light from a downward-facing emitter.
  const glm::vec3 ceiling = mean_around(r.image, pixel_of(scene, s.width, s.height, {-0.10f, 0.5488f, -0.45f}), 0);
  EXPECT_LT(ceiling.x + ceiling.y + ceiling.z, 1e-4f);

  EXPECT_EQ(ctx->validation_messages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BuiltinRender, ::testing::Values("cornell", "cornell-glossy"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });
