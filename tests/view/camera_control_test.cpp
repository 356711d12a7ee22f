// The viewer's camera control: the home view is the scene camera exactly,
// orbits keep the distance to the target, a full turn comes back, pitch
// stops short of the pole, zoom is geometric, pan and fly translate, and
// the printed render flags rebuild the same camera.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/camera.h"
#include "view/camera_control.h"

namespace vsl {
namespace {

Camera scene_camera() {
  return look_at_camera({0.3f, 1.0f, 3.5f}, {0.0f, 0.9f, 0.0f}, {0, 1, 0}, 0.69f);
}
Bounds box() {
  Bounds b;
  b.lo = glm::vec3(-1.0f, 0.0f, -1.0f);
  b.hi = glm::vec3(1.0f, 2.0f, 1.0f);
  return b;
}
void expect_near(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(CameraControl, HomeIsTheSceneCamera) {
  const Camera c = scene_camera();
  const Camera h = CameraControl(c, box()).camera();
  expect_near(h.position, c.position, 1e-5f);
  expect_near(h.forward, c.forward, 1e-5f);
  expect_near(h.up, c.up, 1e-5f);
  EXPECT_FLOAT_EQ(h.yfov, c.yfov);
}

TEST(CameraControl, OrbitKeepsTheTargetDistanceAndAFullTurnReturns) {
  CameraControl cc(scene_camera(), box());
  const Camera h = cc.camera();
  // The target lies on the home view ray; find it from the first orbit.
  cc.orbit(0.7f, 0.2f);
  const Camera o = cc.camera();
  EXPECT_GT(glm::length(o.position - h.position), 0.1f);
  EXPECT_NEAR(glm::length(o.forward), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(o.forward, o.up), 0.0f, 1e-5f);
  // Both views look at the same point: the rays' closest approach is ~0.
  const glm::vec3 n = glm::cross(h.forward, o.forward);
  EXPECT_NEAR(glm::dot(o.position - h.position, glm::normalize(n)), 0.0f, 1e-4f);
  cc.orbit(-0.7f + float(2.0 * M_PI), -0.2f);
  expect_near(cc.camera().position, h.position, 1e-4f);
}

TEST(CameraControl, PitchStopsShortOfThePole) {
  CameraControl cc(scene_camera(), box());
  cc.orbit(0.0f, 10.0f);
  const Camera c = cc.camera();
  EXPECT_LT(glm::dot(-c.forward, glm::vec3(0, 1, 0)), std::sin(1.5533f) + 1e-5f);
  EXPECT_GT(glm::dot(-c.forward, glm::vec3(0, 1, 0)), 0.999f);
  EXPECT_NEAR(glm::length(c.up), 1.0f, 1e-5f);
}

TEST(CameraControl, ZoomIsGeometricTowardTheTarget) {
  CameraControl cc(scene_camera(), box());
  const Camera h = cc.camera();
  CameraControl far = cc;
  far.zoom(-100.0f);  // clamped, but moves away along the view ray
  cc.zoom(3.0f);
  const Camera z = cc.camera();
  expect_near(z.forward, h.forward, 1e-5f);
  // Home distance d; after 3 steps 0.729 d. The target is where both agree.
  const float moved = glm::length(z.position - h.position);
  const float d = moved / (1.0f - 0.729f);
  EXPECT_NEAR(glm::length(far.camera().position - (h.position + h.forward * d)), 100.0f * cc.scene_size(), 1e-2f);
}

TEST(CameraControl, PanAndFlyTranslateTheView) {
  CameraControl cc(scene_camera(), box());
  const Camera h = cc.camera();
  cc.pan(0.25f, 0.0f);
  const Camera p = cc.camera();
  expect_near(p.forward, h.forward, 1e-5f);
  const glm::vec3 right = glm::normalize(glm::cross(h.forward, h.up));
  EXPECT_LT(glm::dot(p.position - h.position, right), 0.0f);  // the scene follows the cursor
  cc.reset();
  cc.fly({0.0f, 0.0f, 0.5f});
  const Camera f = cc.camera();
  expect_near(f.position, h.position + 0.5f * h.forward, 1e-5f);
  cc.reset();
  expect_near(cc.camera().position, h.position, 1e-6f);
}

TEST(CameraControl, RenderFlagsRebuildTheCamera) {
  CameraControl cc(scene_camera(), box());
  cc.orbit(0.4f, -0.1f);
  cc.zoom(1.5f);
  const Camera c = cc.camera();
  const std::string flags = camera_render_flags(c);
  float v[10];
  ASSERT_EQ(std::sscanf(flags.c_str(), "--look-at %f,%f,%f,%f,%f,%f,%f,%f,%f --fov %f", &v[0], &v[1], &v[2], &v[3],
                        &v[4], &v[5], &v[6], &v[7], &v[8], &v[9]),
            10)
      << flags;
  const Camera r = look_at_camera({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, v[9] * float(M_PI) / 180.0f);
  expect_near(r.position, c.position, 1e-5f);
  expect_near(r.forward, c.forward, 1e-5f);
  expect_near(r.up, c.up, 1e-5f);
  EXPECT_NEAR(r.yfov, c.yfov, 1e-6f);
}

TEST(CameraControl, LookAtRefusesDegenerateInput) {
  EXPECT_THROW(look_at_camera({1, 1, 1}, {1, 1, 1}, {0, 1, 0}, 0.7f), Error);
  EXPECT_THROW(look_at_camera({0, 0, 0}, {0, 1, 0}, {0, 1, 0}, 0.7f), Error);
  EXPECT_THROW(look_at_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, NAN), Error);
  EXPECT_THROW(look_at_camera({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 3.2f), Error);
}

}  // namespace
}  // namespace vsl
