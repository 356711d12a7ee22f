// Light tracing: source powers, energy conservation in a closed Lambertian
// box (bounce k+1 carries albedo times bounce k), emission distributions,
// determinism, the light-count target and record validity on the shipped
// scenes. Bounds are 4 standard errors of the estimate plus float rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "host/light_sources.h"
#include "host/light_tracer.h"
#include "host/ray_scene.h"
#include "scene/texture_lookup.h"
#include "host_scenes.h"
#include "light_stats.h"
#include "support/adversarial_scenes.h"
#include "scene/builtin.h"

using namespace vsl;
using namespace vsl::host_test;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kAlbedo = 0.5f;

// A closed unit-ish box of albedo 0.5 (exactly Lambert).
Scene closed_box() {
  Scene s;
  s.materials.push_back(lambert(kAlbedo));
  add_box(s, {-1.0f, 0.0f, -1.0f}, {1.0f, 1.5f, 1.0f}, 0);
  return s;
}

// The same box with a single-sided emissive quad under the ceiling, facing
// down; the quad reflects with the same albedo on both sides.
Scene box_with_emitter(bool double_sided = false, float height = 1.4f) {
  Scene s = closed_box();
  Material e = lambert(kAlbedo);
  e.emission = glm::vec3(4.0f, 2.0f, 1.0f);
  e.double_sided = double_sided;
  s.materials.push_back(e);
  // Counter-clockwise seen from below: faces -y.
  add_quad(s, {-0.2f, height, -0.2f}, {0.2f, height, -0.2f}, {0.2f, height, 0.2f},
           {-0.2f, height, 0.2f}, 1);
  return s;
}

PunctualLight point_light() {
  PunctualLight l;
  l.type = PunctualLight::Type::Point;
  l.position = glm::vec3(0.3f, 0.8f, -0.2f);
  l.color = glm::vec3(0.2f, 0.5f, 1.0f);
  l.intensity = 3.0f;
  return l;
}

PunctualLight spot_light() {
  PunctualLight l;
  l.type = PunctualLight::Type::Spot;
  l.position = glm::vec3(0.0f, 1.3f, 0.0f);
  l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  l.color = glm::vec3(1.0f, 0.9f, 0.8f);
  l.intensity = 5.0f;
  l.inner_cone = 0.3f;
  l.outer_cone = 0.6f;
  return l;
}

PunctualLight directional_light() {
  PunctualLight l;
  l.type = PunctualLight::Type::Directional;
  l.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  l.color = glm::vec3(1.0f, 1.0f, 0.5f);
  l.intensity = 2.0f;
  return l;
}

LightSet trace(const Scene& s, std::uint64_t target, std::uint64_t seed = 1, int max_depth = 8,
               int threads = 0) {
  const RayScene rays(s);
  LightTraceOptions o;
  o.target_lights = target;
  o.seed = seed;
  o.max_depth = max_depth;
  o.threads = threads;
  return trace_lights(rays, s, o);
}

glm::dvec3 bounce_sum(const LightSet& set, int bounce) {
  glm::dvec3 sum(0.0);
  for (const VirtualLight& l : set.lights)
    if (l.bounce == bounce) sum += glm::dvec3(l.phi);
  return sum;
}

void expect_rel_near(const glm::dvec3& got, const glm::dvec3& want, double rel) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], rel * std::abs(want[c])) << "channel " << c;
}

// Energy: every photon hits a wall first, so bounce 1 carries the emitted
// power, and each bounce passes on the albedo.
void check_energy(const Scene& s, const char* what) {
  SCOPED_TRACE(what);
  const int depth = 12;
  const LightSet set = trace(s, 300000, 3, depth);
  const auto x = power_by_bounce(set, depth);
  const double emitted = set.emitted_power.x + set.emitted_power.y + set.emitted_power.z;
  const Estimate b1 = total(x[1]);
  EXPECT_NEAR(b1.value, emitted, 4.0 * b1.se + 1e-5 * emitted);
  std::printf("[ energy   ] %s: %llu paths, bounce 1 = %.6f of emitted (se %.2g)\n", what,
              (unsigned long long)set.paths, b1.value / emitted, b1.se / emitted);
  for (int k = 1; k <= 6; ++k) {
    const Estimate r = ratio(x[std::size_t(k + 1)], x[std::size_t(k)]);
    EXPECT_NEAR(r.value, kAlbedo, 4.0 * r.se + 1e-5) << "bounce " << k + 1 << " / " << k;
    if (k >= 3) {
      EXPECT_GT(r.se, 0.0);  // Russian roulette makes these random
    }
    std::printf("[ energy   ] %s: bounce %d/%d = %.5f +- %.5f\n", what, k + 1, k, r.value, r.se);
  }
}

}  // namespace

TEST(HostLightTracer, ClosedBoxConservesEnergyWithPointLight) {
  Scene s = closed_box();
  s.lights.push_back(point_light());
  check_energy(s, "point light");
}

TEST(HostLightTracer, ClosedBoxConservesEnergyWithAreaEmitter) {
  check_energy(box_with_emitter(), "single-sided quad");
  check_energy(box_with_emitter(true, 0.7f), "double-sided quad mid-air");
}

TEST(HostLightTracer, PunctualBounceZeroRecordsSumToTheirPower) {
  const PunctualLight lights[] = {point_light(), spot_light(), directional_light()};
  const LightKind kinds[] = {LightKind::Point, LightKind::Spot, LightKind::Directional};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(i);
    Scene s = closed_box();
    s.lights.push_back(lights[i]);
    const glm::dvec3 I = glm::dvec3(lights[i].color) * double(lights[i].intensity);
    glm::dvec3 want;
    if (i == 0) want = 4.0 * kPi * I;
    if (i == 1) {
      const double ci = std::cos(0.3), co = std::cos(0.6);
      want = 2.0 * kPi * I * ((1.0 - ci) + (ci - co) / 3.0);
    }
    if (i == 2) want = kPi * double(s.bounds.radius()) * double(s.bounds.radius()) * I;
    const LightSet set = trace(s, 5000);
    expect_rel_near(set.emitted_power, want, 1e-6);
    expect_rel_near(bounce_sum(set, 0), want, 1e-5);  // one source: exact
    for (const VirtualLight& l : set.lights) ASSERT_TRUE(l.bounce != 0 || l.kind == kinds[i]);
  }
}

TEST(HostLightTracer, SourcesAreChosenInProportionToPower) {
  Scene s = box_with_emitter();
  s.lights = {point_light(), spot_light(), directional_light()};
  const LightSet set = trace(s, 60000);
  const SourceTable table = build_sources(s);
  const auto paths = path_ranges(set.lights);
  ASSERT_EQ(paths.size(), set.paths);
  // Per kind, the bounce-0 power per path is power/(P_s * P) or 0.
  const LightKind kinds[] = {LightKind::AreaSample, LightKind::Point, LightKind::Spot,
                             LightKind::Directional};
  for (LightKind kind : kinds) {
    glm::dvec3 want(0.0);
    for (const LightSource& src : table.sources)
      if ((kind == LightKind::AreaSample && src.type == LightSource::Type::Triangle) ||
          (kind == LightKind::Point && src.type == LightSource::Type::Point) ||
          (kind == LightKind::Spot && src.type == LightSource::Type::Spot) ||
          (kind == LightKind::Directional && src.type == LightSource::Type::Directional))
        want += src.power;
    for (int c = 0; c < 3; ++c) {
      std::vector<double> x(paths.size(), 0.0);
      for (std::size_t i = 0; i < paths.size(); ++i) {
        const VirtualLight& l = set.lights[paths[i].first];
        if (l.kind == kind) x[i] = l.phi[c];
      }
      const Estimate e = total(x);
      EXPECT_NEAR(e.value, want[c], 4.0 * e.se + 1e-5 * want[c]) << int(kind) << " channel " << c;
    }
  }
  expect_rel_near(set.emitted_power, table.total_power, 1e-12);
}

TEST(HostLightTracer, SpotPhotonsFollowTheGltfFalloff) {
  Scene s = closed_box();
  s.lights.push_back(spot_light());
  const LightSet set = trace(s, 40000, 9, 1);  // bounce 0 and the first hit
  const double ci = std::cos(0.3), co = std::cos(0.6);
  const double cap = 1.0 - ci, band = (ci - co) / 3.0;
  // The first hit's w_in is minus the emitted direction. Inside the inner
  // cone the intensity is flat: the fraction there is cap / (cap + band).
  // In the band the density in cos is proportional to t^2.
  int n = 0, inner = 0;
  double t_sum = 0.0, band_n = 0.0;
  for (const VirtualLight& l : set.lights) {
    if (l.bounce != 1) continue;
    const double c = glm::dot(-l.w_in, glm::vec3(0, -1, 0));
    ASSERT_GE(c, co - 1e-5);
    ++n;
    if (c >= ci) {
      ++inner;
    } else {
      t_sum += (c - co) / (ci - co);
      band_n += 1.0;
    }
  }
  const double p = cap / (cap + band);
  EXPECT_NEAR(double(inner) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
  // t has density 3 t^2 on [0, 1]: mean 3/4, variance 3/5 - 9/16 = 3/80.
  EXPECT_NEAR(t_sum / band_n, 0.75, 4.0 * std::sqrt(3.0 / 80.0 / band_n));
}

TEST(HostLightTracer, AreaEmissionIsCosineAboutTheEmittingSide) {
  for (bool two : {false, true}) {
    SCOPED_TRACE(two ? "double-sided" : "single-sided");
    const Scene s = box_with_emitter(two, 0.7f);
    const LightSet set = trace(s, 40000, 4, 1);
    const auto paths = path_ranges(set.lights);
    int n = 0, down = 0;
    double cos_sum = 0.0;
    for (const auto& [a, b] : paths) {
      const VirtualLight& e = set.lights[a];
      ASSERT_EQ(e.kind, LightKind::AreaSample);
      ASSERT_EQ(e.material, 1);
      ASSERT_NEAR(std::fabs(e.n.y), 1.0f, 1e-6f);
      if (!two) {
        ASSERT_LT(e.n.y, 0.0f);  // the front (counter-clockwise) side only
      }
      down += e.n.y < 0.0f;
      if (b - a < 2) continue;
      const VirtualLight& hit = set.lights[a + 1];
      cos_sum += glm::dot(-hit.w_in, e.n);
      ++n;
    }
    // Cosine emission: E[cos] = 2/3, Var = 1/2 - 4/9 = 1/18.
    EXPECT_NEAR(cos_sum / n, 2.0 / 3.0, 4.0 * std::sqrt(1.0 / 18.0 / n));
    if (two) {
      EXPECT_NEAR(double(down) / paths.size(), 0.5, 4.0 * std::sqrt(0.25 / paths.size()));
    }
    const double le = 4.0 + 2.0 + 1.0, area = 0.16;
    EXPECT_NEAR(set.emitted_power.x + set.emitted_power.y + set.emitted_power.z,
                kPi * area * le * (two ? 2.0 : 1.0), 1e-4);
  }
}

TEST(HostLightTracer, SameSeedSameRecordsForAnyThreadCount) {
  const Scene s = load_scene("cornell-glossy");
  const LightSet a = trace(s, 20000, 7, 8, 1);
  const LightSet b = trace(s, 20000, 7, 8, 2);
  ASSERT_EQ(a.lights.size(), b.lights.size());
  EXPECT_EQ(a.paths, b.paths);
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    const VirtualLight& x = a.lights[i];
    const VirtualLight& y = b.lights[i];
    ASSERT_TRUE(x.p == y.p && x.n == y.n && x.w_in == y.w_in && x.phi == y.phi &&
                x.radius == y.radius && x.material == y.material && x.bounce == y.bounce &&
                x.kind == y.kind && x.base_color == y.base_color && x.tangent == y.tangent &&
                x.spot_cos == y.spot_cos)
        << "record " << i;
  }
  const LightSet c = trace(s, 20000, 8, 8, 2);
  std::size_t same = 0;
  for (std::size_t i = 0; i < std::min(a.lights.size(), c.lights.size()); ++i)
    same += a.lights[i].p == c.lights[i].p;
  EXPECT_LT(same, a.lights.size() / 100);
}

TEST(HostLightTracer, StopsAtTheFirstPathThatReachesTheTarget) {
  const Scene s = load_scene("cornell-glossy");
  for (std::uint64_t target : {1ull, 7ull, 1000ull, 12345ull, 50000ull}) {
    SCOPED_TRACE(target);
    const LightSet set = trace(s, target);
    const auto paths = path_ranges(set.lights);
    ASSERT_EQ(paths.size(), set.paths);
    EXPECT_GE(set.lights.size(), target);
    EXPECT_LT(paths.back().first, target);  // without the last path: fewer than target
  }
  EXPECT_TRUE(trace(s, 0).lights.empty());
}

TEST(HostLightTracer, DepthLimitAndMirrors) {
  Scene s = closed_box();
  Material mirror;
  mirror.base_color = glm::vec4(1.0f);
  mirror.metallic = 1.0f;
  mirror.roughness = 0.0f;
  s.materials.push_back(mirror);
  for (int t = 0; t < 2; ++t) s.primitives[0].index_count -= 3;  // floor (first face) -> mirror
  s.primitives.insert(s.primitives.begin(), Primitive{0, 6, 1});
  s.primitives[1].first_index = 6;
  s.lights.push_back(point_light());
  ASSERT_EQ(material_of_triangle(s, 0), 1);
  ASSERT_EQ(material_of_triangle(s, 2), 0);
  const LightSet set = trace(s, 20000, 2, 3);
  int deepest = 0;
  for (const VirtualLight& l : set.lights) {
    EXPECT_NE(l.material, 1);  // no light on the mirror
    deepest = std::max(deepest, l.bounce);
  }
  EXPECT_EQ(deepest, 3);
  const LightSet direct = trace(s, 100, 2, 0);
  EXPECT_EQ(direct.paths, 100u);
  for (const VirtualLight& l : direct.lights) EXPECT_EQ(l.bounce, 0);
}

TEST(HostLightTracer, NoSourceNoLights) {
  const Scene s = closed_box();
  const LightSet set = trace(s, 100);
  EXPECT_TRUE(set.lights.empty());
  EXPECT_EQ(set.paths, 0u);
  const RayScene rays(s);
  LightTraceOptions o;
  o.max_depth = -1;
  EXPECT_THROW(trace_lights(rays, s, o), Error);
}

TEST(HostLightTracer, ShippedScenesGiveFiniteWellOrientedRecords) {
  for (const char* name : {"cornell", "cornell-glossy"}) {
    SCOPED_TRACE(name);
    const Scene s = load_scene(name);
    const LightSet set = trace(s, 20000);
    ASSERT_GE(set.lights.size(), 20000u);
    int surface = 0;
    for (const VirtualLight& l : set.lights) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_TRUE(std::isfinite(l.p[c]) && std::isfinite(l.n[c]) && std::isfinite(l.w_in[c]));
        ASSERT_TRUE(std::isfinite(l.phi[c]) && l.phi[c] >= 0.0f);
        ASSERT_TRUE(std::isfinite(l.base_color[c]));
      }
      if (l.kind != LightKind::Surface) continue;
      ++surface;
      ASSERT_GE(l.bounce, 1);
      ASSERT_GE(l.material, 0);
      ASSERT_NEAR(glm::length(l.n), 1.0f, 1e-5f);
      ASSERT_NEAR(glm::length(l.w_in), 1.0f, 1e-5f);
      ASSERT_GT(glm::dot(l.n, l.w_in), 0.0f);
      ASSERT_NEAR(glm::length(glm::vec3(l.tangent)), 1.0f, 1e-5f);
      // Inside the box (no leaks through the walls).
      ASSERT_TRUE(glm::all(glm::greaterThanEqual(l.p, s.bounds.lo - 1e-4f)) &&
                  glm::all(glm::lessThanEqual(l.p, s.bounds.hi + 1e-4f)));
    }
    EXPECT_GT(surface, 10000);
  }
}

TEST(HostTexture, BilinearSrgbRepeat) {
  Texture t;
  t.width = 2;
  t.height = 1;
  t.rgba8 = {255, 0, 0, 255, 0, 0, 255, 0};
  // Texel centres at u = 0.25 and 0.75.
  EXPECT_NEAR(sample_texture(t, {0.25f, 0.5f}).x, 1.0f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {0.75f, 0.5f}).z, 1.0f, 1e-6f);
  const glm::vec4 mid = sample_texture(t, {0.5f, 0.5f});
  EXPECT_NEAR(mid.x, 0.5f, 1e-6f);  // filtered after decoding
  EXPECT_NEAR(mid.z, 0.5f, 1e-6f);
  EXPECT_NEAR(mid.w, 0.5f, 1e-6f);
  // Repeat: u = 0 lies between the last and the first texel.
  EXPECT_NEAR(sample_texture(t, {0.0f, 0.5f}).x, 0.5f, 1e-6f);
  EXPECT_NEAR(sample_texture(t, {1.25f, 3.5f}).x, 1.0f, 1e-6f);
  t.rgba8 = {128, 128, 128, 255, 128, 128, 128, 255};
  EXPECT_NEAR(sample_texture(t, {0.3f, 0.1f}).y, 0.21586f, 1e-4f);  // sRGB 128
}

TEST(HostLightTracer, RecordsCarryTheTexturedBaseColour) {
  Scene s = closed_box();
  Texture t;
  t.width = t.height = 1;
  t.rgba8 = {255, 128, 0, 255};
  s.textures.push_back(t);
  s.materials[0].base_color_texture.texture = 0;
  s.lights.push_back(point_light());
  const LightSet set = trace(s, 1000);
  for (const VirtualLight& l : set.lights) {
    if (l.kind == LightKind::Surface) {
      ASSERT_NEAR(l.base_color.x, kAlbedo, 1e-6f);
      ASSERT_NEAR(l.base_color.y, kAlbedo * 0.21586f, 1e-4f);
      ASSERT_EQ(l.base_color.z, 0.0f);
    }
  }
}

// The renderer's merging of a sun's bounce-0 records (merge_directional):
// one record per directional light, first in the set, carrying the sun's
// whole power (every path of a scene lit only by it starts there), and the
// target counts the other records only; the same bits for 1 and 2 threads.
TEST(HostLightTracer, DirectionalRecordsMergeIntoOne) {
  const Scene s = test::sunlit_box_scene();
  const RayScene rays(s);
  LightTraceOptions o;
  o.target_lights = 2000;
  o.merge_directional = true;
  const LightSet set = trace_lights(rays, s, o);
  ASSERT_FALSE(set.lights.empty());
  EXPECT_EQ(set.lights[0].kind, LightKind::Directional);
  std::size_t directional = 0, others = 0;
  for (const VirtualLight& l : set.lights) (l.kind == LightKind::Directional ? directional : others)++;
  EXPECT_EQ(directional, 1u);
  EXPECT_GE(others, 2000u);
  const glm::dvec3 power = punctual_power(s.lights[0], s.bounds);
  EXPECT_NEAR(set.lights[0].phi.x / power.x, 1.0, 1e-4);
  o.threads = 1;
  const LightSet one = trace_lights(rays, s, o);
  o.threads = 2;
  const LightSet two = trace_lights(rays, s, o);
  ASSERT_EQ(one.lights.size(), two.lights.size());
  EXPECT_EQ(one.lights[0].phi, two.lights[0].phi);
  EXPECT_EQ(one.paths, two.paths);
}
