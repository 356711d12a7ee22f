// What the columns rebuild from a light instead of loading it: the packed
// light (shared/light.h) unpacks to exactly light_eval, and the shadow maps'
// placement (shared/light_shadow.h) is where the shadow pass drew them.
#include <cfloat>

#include <gtest/gtest.h>

#include "render/columns.h"
#include "scene/builtin.h"
#include "shared/light_shadow.h"
#include "vsl_cases.h"

using namespace vsl;
using namespace vsl::test;
using shader::LightEval;
using shader::VslLight;

namespace {

std::vector<std::pair<std::string, VslLight>> lights_of_every_kind() {
  std::vector<std::pair<std::string, VslLight>> v;
  for (const test::Material* m : {&kDiffuse, &kPlastic, &kGlossy, &kAniso})
    v.emplace_back(std::string("surface_") + m->name,
                   surface_light(*m, unit(0.2f, 0.1f, 1.0f), 1.3f, 0.2f, unit(0.4f, 0.3f, -1.0f)));
  const int kinds[] = {VL_AREA, VL_POINT, VL_SPOT, VL_DIRECTIONAL};
  for (int kind : kinds) {
    VslLight L{};
    L.p_radius = glm::vec4(0.3f, -0.2f, 1.1f, 0.05f);
    L.n_kind = glm::vec4(unit(-0.2f, 0.3f, -1.0f), float(kind));
    L.phi = glm::vec4(1.0f, 0.7f, 0.4f, 0.0f);
    L.base = glm::vec4(0.95f, 0.8f, 0.0f, 0.0f);
    L.extra = glm::vec4(1.5f, 1.0f, 0.0f, 0.4f);
    v.emplace_back("kind_" + std::to_string(kind), L);
  }
  return v;
}

void expect_equal(const glm::vec3& a, const glm::vec3& b, const std::string& what) {
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]) << what << " component " << c;
}

}  // namespace

TEST(LightPack, UnpacksToExactlyTheLightEval) {
  for (const auto& [name, L] : lights_of_every_kind()) {
    const LightEval e = shader::light_eval(L);
    const LightEval u = shader::unpack_light_eval(L, shader::pack_light_eval(e));
    EXPECT_EQ(u.kind, e.kind) << name;
    expect_equal(u.n, e.n, name + " n");
    expect_equal(u.w_in, e.w_in, name + " w_in");
    expect_equal(u.brdf.base_color, e.brdf.base_color, name + " base colour");
    expect_equal(u.brdf.dielectric_f0, e.brdf.dielectric_f0, name + " f0");
    EXPECT_EQ(u.brdf.metallic, e.brdf.metallic) << name;
    EXPECT_EQ(u.brdf.alpha_t, e.brdf.alpha_t) << name;
    EXPECT_EQ(u.brdf.alpha_b, e.brdf.alpha_b) << name;
    EXPECT_EQ(u.brdf.dielectric_f90, e.brdf.dielectric_f90) << name;
    EXPECT_EQ(u.spec_prob, e.spec_prob) << name;
    expect_equal(u.frame.t, e.frame.t, name + " frame t");
    expect_equal(u.frame.b, e.frame.b, name + " frame b");
    expect_equal(u.frame.n, e.frame.n, name + " frame n");
    // What the packing relies on: n is the light's, and b completes it.
    expect_equal(e.frame.n, glm::vec3(L.n_kind), name + " n is the light's");
    if (!shader::light_has_brdf(e.kind)) continue;
    EXPECT_NEAR(glm::length(e.frame.t), 1.0f, 1e-5f) << name;
    EXPECT_NEAR(glm::length(e.frame.b), 1.0f, 1e-5f) << name;
    EXPECT_NEAR(glm::dot(e.frame.t, e.frame.n), 0.0f, 1e-5f) << name;
  }
}

TEST(LightPack, ShadowPlacementIsTheLightsOwn) {
  const Scene scene = load_scene("cornell-glossy");
  const float R = scene.bounds.radius();
  ASSERT_GT(R, 0.0f);
  for (const auto& [name, L] : lights_of_every_kind()) {
    const GpuLight g = shadow_entry(L, scene, 0.5f, 7u);
    const int kind = shader::light_kind(L);
    const glm::vec3 p(L.p_radius), n(L.n_kind), at(g.position);
    expect_equal(glm::vec3(g.axis), n, name + " axis");
    EXPECT_EQ(g.intensity.x, 0.5f) << name;
    EXPECT_EQ(g.intensity.y, 7.0f) << name;
    if (kind == VL_DIRECTIONAL) {
      EXPECT_EQ(int(g.position.w), LIGHT_DIRECTIONAL) << name;
      EXPECT_LT(glm::length(at - scene.bounds.center()), 1e-6f * R) << name;
    } else if (kind == VL_SURFACE || kind == VL_AREA) {
      // A hemicube just off the surface, on the light's side.
      EXPECT_EQ(int(g.position.w), LIGHT_HEMI) << name;
      // Within the rounding of p itself.
      const float ulp = 4.0f * FLT_EPSILON * (glm::length(p) + R);
      EXPECT_NEAR(glm::dot(at - p, n), float(CONFIG_LIGHT_LIFT) * R, ulp) << name;
      EXPECT_LT(glm::length(glm::cross(at - p, n)), 1e-6f * R) << name;
    } else {
      EXPECT_EQ(int(g.position.w), LIGHT_POINT) << name;
      expect_equal(at, p, name + " centre");
    }
    EXPECT_GT(g.shadow.z, g.shadow.y) << name << ": the maps' range";
  }
}
