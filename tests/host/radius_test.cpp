// VSL radii from k-nearest-neighbour distances: a regular grid, the constant
// mode, duplicates, too few lights, and the statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "host/radius.h"
#include "host_scenes.h"
#include "host/light_tracer.h"
#include "host/ray_scene.h"
#include "scene/builtin.h"

using namespace vsl;
using namespace vsl::host_test;

namespace {

std::vector<VirtualLight> grid(int n, float h, glm::vec3 origin = glm::vec3(0.0f)) {
  std::vector<VirtualLight> out;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        VirtualLight l;
        l.p = origin + h * glm::vec3(float(x), float(y), float(z));
        out.push_back(l);
      }
  return out;
}

Scene unit_scene() {
  Scene s;
  s.bounds.extend(glm::vec3(-1.0f));
  s.bounds.extend(glm::vec3(1.0f));  // radius sqrt(3)
  return s;
}

bool interior(const glm::vec3& p, int n, float h, glm::vec3 origin) {
  const glm::vec3 q = (p - origin) / h;
  for (int c = 0; c < 3; ++c)
    if (q[c] < 0.5f || q[c] > float(n) - 1.5f) return false;
  return true;
}

}  // namespace

TEST(HostRadius, GridInteriorGetsTheSpacingTimesScale) {
  for (float h : {1e-3f, 0.1f, 100.0f}) {
    SCOPED_TRACE(h);
    const int n = 12;
    const glm::vec3 origin(3.0f * h, -7.0f * h, 1.0f * h);
    auto lights = grid(n, h, origin);
    RadiusOptions o;
    o.k = 6;
    o.scale = 1.5f;
    const RadiusStats st = assign_radii(lights, unit_scene(), o);
    int checked = 0;
    for (const VirtualLight& l : lights) {
      if (!interior(l.p, n, h, origin)) continue;
      // The 6 axis neighbours are at h; the next shell at h sqrt(2).
      ASSERT_NEAR(l.radius, 1.5f * h, 1e-4f * h);
      ++checked;
    }
    EXPECT_EQ(checked, (n - 2) * (n - 2) * (n - 2));
    EXPECT_LE(st.min, st.median);
    EXPECT_LE(st.median, st.max);
    EXPECT_NEAR(st.median, 1.5f * h, 1e-4f * h);  // most points are interior
    // Corners have 3 neighbours at h, 3 at h sqrt(2): the 6th is at h sqrt(2).
    EXPECT_NEAR(st.max, 1.5f * h * std::sqrt(2.0f), 1e-4f * h);
  }
}

TEST(HostRadius, ConstantModeUsesTheSceneRadius) {
  auto lights = grid(4, 0.1f);
  RadiusOptions o;
  o.constant = true;
  o.constant_fraction = 0.02f;
  const RadiusStats st = assign_radii(lights, unit_scene(), o);
  const float want = 0.02f * std::sqrt(3.0f);
  for (const VirtualLight& l : lights) EXPECT_FLOAT_EQ(l.radius, want);
  EXPECT_FLOAT_EQ(st.min, want);
  EXPECT_FLOAT_EQ(st.median, want);
  EXPECT_FLOAT_EQ(st.max, want);
}

TEST(HostRadius, DuplicatesGiveNoZeroOrNan) {
  const float h = 0.25f;
  auto lights = grid(5, h);
  const std::size_t unique = lights.size();
  for (std::size_t i = 0; i < unique; ++i) lights.push_back(lights[i]);  // every point twice
  VirtualLight stacked;
  stacked.p = glm::vec3(2.0f * h, 2.0f * h, 2.0f * h + 0.3f * h);  // 0.3 h from a grid point
  for (int i = 0; i < 50; ++i) lights.push_back(stacked);           // e.g. a point light's records
  RadiusOptions o;
  o.k = 4;
  assign_radii(lights, unit_scene(), o);
  for (const VirtualLight& l : lights) {
    ASSERT_TRUE(std::isfinite(l.radius));
    ASSERT_GT(l.radius, 0.0f);
  }
  // The stack of 50 holds more than k lights at one point: the nearest
  // light elsewhere sets its radius.
  EXPECT_NEAR(lights.back().radius, 0.3f * h, 1e-5f);
  // A doubled interior grid point: its twin (0), then its neighbours' pairs
  // at h, so the 4th other light is at h.
  EXPECT_NEAR(lights[std::size_t(1 * 25 + 1 * 5 + 1)].radius, h, 1e-5f);
}

TEST(HostRadius, FewLightsAndCoincidentLights) {
  std::vector<VirtualLight> three(3);
  three[0].p = glm::vec3(0, 0, 0);
  three[1].p = glm::vec3(1, 0, 0);
  three[2].p = glm::vec3(3, 0, 0);
  RadiusOptions o;  // k = 10 > 2 others: the farthest
  assign_radii(three, unit_scene(), o);
  EXPECT_FLOAT_EQ(three[0].radius, 3.0f);
  EXPECT_FLOAT_EQ(three[1].radius, 2.0f);
  EXPECT_FLOAT_EQ(three[2].radius, 3.0f);

  std::vector<VirtualLight> same(20);
  for (VirtualLight& l : same) l.p = glm::vec3(0.5f);
  assign_radii(same, unit_scene(), o);
  for (const VirtualLight& l : same) EXPECT_FLOAT_EQ(l.radius, 0.01f * std::sqrt(3.0f));

  std::vector<VirtualLight> one(1);
  assign_radii(one, unit_scene(), o);
  EXPECT_FLOAT_EQ(one[0].radius, 0.01f * std::sqrt(3.0f));

  std::vector<VirtualLight> none;
  const RadiusStats st = assign_radii(none, unit_scene(), o);
  EXPECT_EQ(st.max, 0.0f);
}

TEST(HostRadius, BadOptionsAndPositionsThrow) {
  auto lights = grid(3, 1.0f);
  RadiusOptions o;
  o.k = 0;
  EXPECT_THROW(assign_radii(lights, unit_scene(), o), Error);
  o.k = 3;
  o.scale = 0.0f;
  EXPECT_THROW(assign_radii(lights, unit_scene(), o), Error);
  o.scale = 1.0f;
  lights[4].p.y = NAN;
  EXPECT_THROW(assign_radii(lights, unit_scene(), o), Error);
}

// Issue 12, finding 4: the renderer sizes the indirect lights among
// themselves. In the Cornell box a third of the records are samples on the
// small emitter; counted as neighbours they shrank the radii of the indirect
// lights on the walls and ceiling around it. assign_indirect_radii against a
// brute-force k-th nearest distance over the indirect lights alone, and
// radius 0 at bounce 0.
TEST(HostRadius, IndirectLightsAreSizedAmongThemselves) {
  const Scene scene = load_scene("cornell");
  const RayScene rays(scene);
  LightTraceOptions lo;
  lo.target_lights = 3000;
  std::vector<VirtualLight> lights = trace_lights(rays, scene, lo).lights;
  RadiusOptions ro;
  ro.k = 10;
  ro.scale = 2.0f;
  std::vector<VirtualLight> all = lights;
  assign_radii(all, scene, ro);
  assign_indirect_radii(lights, scene, ro);
  std::vector<glm::vec3> indirect;
  for (const VirtualLight& l : lights)
    if (l.bounce > 0) indirect.push_back(l.p);
  ASSERT_GT(indirect.size(), 1000u);
  int changed = 0, checked = 0;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (lights[i].bounce == 0) {
      EXPECT_EQ(lights[i].radius, 0.0f);
      continue;
    }
    std::vector<float> d;
    for (const glm::vec3& q : indirect) d.push_back(glm::distance(lights[i].p, q));
    std::sort(d.begin(), d.end());  // d[0] is the light itself
    const float expect = ro.scale * d[std::size_t(ro.k)];
    if (expect > 0.0f) {
      EXPECT_NEAR(lights[i].radius, expect, 1e-5f * expect) << "light " << i;
      ++checked;
    }
    changed += std::abs(all[i].radius - lights[i].radius) > 1e-3f * lights[i].radius;
  }
  EXPECT_GT(checked, 1000);
  std::printf("indirect radii: %d of %d change when the bounce-0 records count as neighbours\n", changed, checked);
  EXPECT_GT(changed, 10) << "the stacked bounce-0 records would shrink radii near the light";
}
