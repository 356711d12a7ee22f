// A lamp 0.2 m under a ceiling (issue 12, finding 1): the ceiling's radiance
// in closed form (Lambert's polygon formula) and the floor's, lit only
// through the ceiling, by quadrature of it; the path tracer, the direct
// renderer and brute-force unbiased VPLs (gathered on the CPU; the GPU's
// gather is held to it by Agreement.*) must all match within their noise.
// The path tracer used to lose ~99% of the ceiling's light: its shadow rays
// left the ceiling offset along its normal and aimed at the unmoved emitter
// point, so at grazing angles they hit the emitter itself.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "host/analytic_scenes.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "render/renderer.h"
#include "scene/camera.h"
#include "support/agreement.h"
#include "support/estimators.h"
#include "support/gpu.h"
#include "support/polygon_light.h"

using namespace vsl;
using test::Estimate;
using test::LampScene;
using test::Region;

namespace {

constexpr double kInvPi = 0.31830988618379067;

// Ceiling radiance at x: albedo / pi times the lamp's irradiance.
double ceiling_radiance(const glm::dvec3& x) {
  return LampScene::kAlbedo * kInvPi *
         test::polygon_irradiance(x, {0, -1, 0}, LampScene::lamp(), LampScene::kRadiance);
}

// Whether the segment from a to b crosses the lamp's square (its back is black).
bool through_lamp(const glm::dvec3& a, const glm::dvec3& b) {
  const double t = (LampScene::kLamp - a.y) / (b.y - a.y);
  if (!(t > 0.0 && t < 1.0)) return false;
  const glm::dvec3 p = a + t * (b - a);
  return std::abs(p.x) <= LampScene::kHalf && std::abs(p.z) <= LampScene::kHalf;
}

// Floor radiance at f from one bounce off the ceiling: midpoint quadrature
// over the ceiling, n x n cells, skipping the cells the lamp hides.
double floor_radiance(const glm::dvec3& f, int n) {
  double e = 0.0;
  const double cell = 2.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 y(-1.0 + (i + 0.5) * cell, LampScene::kCeiling, -1.0 + (j + 0.5) * cell);
      if (through_lamp(f, y)) continue;
      const glm::dvec3 d = y - f;
      const double d2 = glm::dot(d, d);
      const double cos_f = d.y / std::sqrt(d2), cos_c = cos_f;
      e += ceiling_radiance(y) * cos_f * cos_c / d2 * cell * cell;
    }
  return LampScene::kAlbedo * kInvPi * e;
}

// The expected image: `value` at each pixel centre's first surface point.
Image analytic_image(const Camera& cam, int size, const std::function<double(const glm::dvec3&, const glm::dvec3&)>& value) {
  Image img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      glm::vec3 o, d;
      camera_ray(cam, size, size, x + 0.5f, y + 0.5f, o, d);
      const float v = float(value(glm::dvec3(o), glm::dvec3(d)));
      for (int c = 0; c < 3; ++c) img.at(x, y)[c] = v;
    }
  return img;
}

// The point where the ray meets the plane y = h, inside the 2 x 2 m square.
bool hit_plane(const glm::dvec3& o, const glm::dvec3& d, double h, glm::dvec3& p) {
  if (std::abs(d.y) < 1e-12) return false;
  const double t = (h - o.y) / d.y;
  if (!(t > 0.0)) return false;
  p = o + t * d;
  return std::abs(p.x) <= 1.0 && std::abs(p.z) <= 1.0;
}

// Blocks of the image (a `blocks` x `blocks` grid) as regions.
std::vector<Region> grid(int blocks) {
  std::vector<Region> out;
  for (int by = 0; by < blocks; ++by)
    for (int bx = 0; bx < blocks; ++bx)
      out.push_back({"block " + std::to_string(bx) + "," + std::to_string(by), float(bx) / blocks,
                     float(bx + 1) / blocks, float(by) / blocks, float(by + 1) / blocks});
  return out;
}

RenderSettings settings(int size, int max_depth) {
  RenderSettings s;
  s.width = s.height = size;
  s.quiet = true;
  s.max_depth = max_depth;
  s.shadow_resolution = 256;
  s.light_shadow_resolution = 128;
  return s;
}

void expect_matches(const char* what, const std::vector<Image>& runs, const Image& expected,
                    const std::vector<Region>& regions, double rel) {
  const std::vector<Estimate> est = test::region_estimates(runs, regions);
  int compared = 0;
  for (std::size_t i = 0; i < regions.size(); ++i) {
    const double want = test::region_mean(expected, regions[i]);
    const Estimate exact{want, 0.0, 1};
    EXPECT_TRUE(test::agree(est[i], exact, 4.0, rel, 1e-4))
        << what << ", " << regions[i].name << ": " << test::describe(est[i]) << ", analytic " << want;
    compared += want > 1e-3;
  }
  EXPECT_GE(compared, int(regions.size() + 2) / 3) << what << ": too few lit regions to compare";
}

}  // namespace

// Seen from below: the ceiling's radiance is albedo / pi times the lamp's
// irradiance everywhere (nothing else reflects: the lamp's back is black),
// out to the edges, where the lamp is seen at grazing angles.
TEST(NearLight, CeilingMatchesLambertsFormula) {
  const int size = 36;
  const Camera cam = look_at_camera({0.0f, 0.5f, 0.0f}, {0.0f, 2.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, glm::radians(100.0f));
  const Scene scene = test::lamp_under_ceiling_scene(false, cam);
  const Image expected = analytic_image(cam, size, [](const glm::dvec3& o, const glm::dvec3& d) {
    glm::dvec3 p, q;
    if (hit_plane(o, d, LampScene::kLamp, q) && std::abs(q.x) <= LampScene::kHalf && std::abs(q.z) <= LampScene::kHalf)
      return 0.0;  // the lamp's black back
    return hit_plane(o, d, LampScene::kCeiling, p) ? ceiling_radiance(p) : 0.0;
  });
  const std::vector<Region> regions = grid(6);
  RenderSettings s = settings(size, 32);
  expect_matches("pt", test::pt_runs(scene, s, 4, 16), expected, regions, 0.02);

  auto ctx = test::make_test_context();
  s.method = Method::Direct;
  s.area_samples = 256;
  expect_matches("direct", test::gpu_runs(*ctx, scene, s, 3), expected, regions, 0.02);
  s.lights = 3000;
  expect_matches("vpl", test::cpu_vpl_runs(scene, s, 4), expected, regions, 0.02);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// The floor under the lamp sees only the ceiling (the lamp faces up). With
// paths of at most two scattering events its radiance is the single bounce
// off the ceiling, integrated over the part of the ceiling the lamp does not
// hide.
TEST(NearLight, FloorLitThroughTheCeiling) {
  const int size = 24;
  const Camera cam = look_at_camera({0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, glm::radians(50.0f));
  const Scene scene = test::lamp_under_ceiling_scene(true, cam);
  const std::vector<Region> regions = {{"centre", 0.35f, 0.65f, 0.35f, 0.65f},
                                       {"left", 0.0f, 0.25f, 0.35f, 0.65f},
                                       {"corner", 0.75f, 1.0f, 0.75f, 1.0f}};
  const Image expected = analytic_image(cam, size, [](const glm::dvec3& o, const glm::dvec3& d) {
    glm::dvec3 p;
    return hit_plane(o, d, 0.0, p) ? floor_radiance(p, 100) : 0.0;
  });
  std::printf("floor centre: analytic %.4f\n", test::region_mean(expected, regions[0]));
  RenderSettings s = settings(size, 2);
  expect_matches("pt", test::pt_runs(scene, s, 4, 32), expected, regions, 0.03);

  auto ctx = test::make_test_context();
  s.method = Method::Direct;
  const Image direct = render(*ctx, scene, s).image;
  EXPECT_EQ(test::region_mean(direct, test::whole_image()), 0.0) << "the floor gets no direct light";
  s.lights = 4000;
  expect_matches("vpl", test::cpu_vpl_runs(scene, s, 6), expected, regions, 0.03);
  EXPECT_EQ(ctx->validation_messages(), 0);
}
