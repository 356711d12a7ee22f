// Direct-light construction: area samples are an unbiased estimate of the
// emitters' area integral, and batches cover every view exactly once.
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/lights.h"
#include "shared/shadow.h"

using namespace vsl;

namespace {

// Two emissive triangles of different size and radiance, plus one point light.
Scene two_emitters() {
  Scene s;
  auto add_tri = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, int mat) {
    const auto base = uint32_t(s.vertices.size());
    for (glm::vec3 p : {a, b, c}) {
      Vertex v;
      v.position = p;
      s.vertices.push_back(v);
      s.bounds.extend(p);
    }
    s.primitives.push_back({uint32_t(s.indices.size()), 3, mat});
    for (uint32_t k = 0; k < 3; ++k) s.indices.push_back(base + k);
  };
  Material dim, bright;
  dim.emission = glm::vec3(1.0f, 2.0f, 3.0f);
  bright.emission = glm::vec3(10.0f);
  s.materials = {dim, bright};
  add_tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);   // area 0.5
  add_tri({0, 0, 1}, {2, 0, 1}, {0, 2, 1}, 1);   // area 2
  PunctualLight pl;
  pl.position = glm::vec3(0.5f, 0.5f, 3.0f);
  pl.intensity = 4.0f;
  s.lights.push_back(pl);
  return s;
}

}  // namespace

TEST(DirectLights, AreaSamplesEstimateEmittedIntegral) {
  const Scene s = two_emitters();
  const int M = 4096;
  const auto lights = build_direct_lights(s, M, 0, 3);
  ASSERT_EQ(lights.size(), std::size_t(M + 1));
  EXPECT_EQ(int(lights[0].position.w), LIGHT_POINT);
  glm::dvec3 sum(0.0);
  for (std::size_t i = 1; i < lights.size(); ++i) {
    EXPECT_EQ(int(lights[i].position.w), LIGHT_AREA_SAMPLE);
    sum += glm::dvec3(lights[i].intensity);
  }
  // E[sum Le*A/(p*M)] = sum Le*A. With stratification over the power CDF the
  // split between the two triangles is exact up to one stratum.
  const glm::dvec3 expect = 0.5 * glm::dvec3(1, 2, 3) + 2.0 * glm::dvec3(10.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / expect[c], 1.0, 0.01) << c;
}

TEST(DirectLights, SamplesLieOnTheirEmitterAndFaceItsNormal) {
  const Scene s = two_emitters();
  const auto lights = build_direct_lights(s, 64, 0, 1);
  for (std::size_t i = 1; i < lights.size(); ++i) {
    const glm::vec3 p(lights[i].position);
    const bool on_first = std::abs(p.z) < 1e-4f && p.x >= -1e-5f && p.y >= -1e-5f && p.x + p.y <= 1.0001f;
    const bool on_second = std::abs(p.z - 1.0f) < 1e-4f && p.x + p.y <= 2.0001f;
    EXPECT_TRUE(on_first || on_second) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(lights[i].axis.z, 1.0f, 1e-6f);  // CCW triangles in the xy plane face +z
  }
}

TEST(DirectLights, BatchesCoverEveryViewOnce) {
  std::vector<GpuLight> lights(10);
  for (auto& l : lights) l.position.w = float(LIGHT_POINT);
  lights[3].position.w = float(LIGHT_DIRECTIONAL);
  lights[5].position.w = lights[6].position.w = float(LIGHT_HEMI);
  std::vector<GpuShadowView> views;
  const auto batches = make_batches(lights, 20, views);
  EXPECT_EQ(views.size(), 7u * 6u + 2u * 5u + 1u);
  std::size_t covered = 0;
  for (const LightBatch& b : batches) {
    EXPECT_LE(b.view_count, 20u);
    // One layer per view, packed: a hemicube's back face takes none.
    EXPECT_EQ(b.layer_count, b.view_count);
    std::vector<bool> used(b.layer_count, false);
    covered += b.light_count;
    for (uint32_t v = b.first_view; v < b.first_view + b.view_count; ++v) {
      const GpuShadowView& view = views[v];
      EXPECT_GE(view.light, b.first_light);
      EXPECT_LT(view.light, b.first_light + b.light_count);
      EXPECT_EQ(view.layer, uint32_t(lights[view.light].shadow.x) + view.face);
      EXPECT_LT(view.layer, b.layer_count);
      if (view.layer < b.layer_count) {
        EXPECT_FALSE(used[view.layer]) << "layer " << view.layer << " twice";
        used[view.layer] = true;
      }
    }
  }
  EXPECT_EQ(covered, lights.size());
  EXPECT_THROW(make_batches(lights, 5, views), vsl::Error);
}

// The lookup picks the face whose projection the shadow pass used, and
// reproduces its depth: the two sides of shaders/shared/shadow.h agree.
TEST(ShadowProjection, LookupMatchesRasterFace) {
  GpuLight L{};
  L.position = glm::vec4(0.2f, -0.1f, 0.4f, float(LIGHT_POINT));
  L.shadow = glm::vec4(12.0f, 0.01f, 10.0f, 0.0f);
  const glm::vec3 pts[] = {{3, 0.1f, 0.2f}, {-2, 1, 0.5f}, {0.1f, 4, -1}, {0.3f, -5, 2},
                           {1, 1, 6}, {-1, 0.5f, -3}, {1.0f, 0.999f, 0.4f}};
  for (glm::vec3 x : pts) {
    const shader::ShadowCoord sc = shader::shadow_coord(L, x, 512.0f);
    const int face = int(sc.layer - 12.0f);
    ASSERT_GE(face, 0);
    ASSERT_LT(face, 6);
    const glm::vec4 clip = shader::cube_face_clip(x - glm::vec3(L.position), face, 0.01f);
    EXPECT_GT(clip.w, 0.0f);
    // Inside the face's frustum, and the same texel and depth.
    EXPECT_LE(std::abs(clip.x), clip.w * 1.0001f);
    EXPECT_LE(std::abs(clip.y), clip.w * 1.0001f);
    EXPECT_NEAR(sc.uv.x, clip.x / clip.w * 0.5f + 0.5f, 1e-6f);
    EXPECT_NEAR(sc.depth, clip.z / clip.w, 1e-6f);
    EXPECT_GT(sc.depth, 0.0f);
    EXPECT_LT(sc.depth, 1.0f);
  }
}

// Reversed depth with no far plane (shared/shadow.h): depth falls with
// distance, and its float32 resolution is relative, so two points 1e-5
// apart in relative distance get different depths from the near plane out
// to 1e7 times it: a near plane at 1e-6 of the scene clips nothing that
// matters and costs no precision far away.
TEST(ShadowProjection, ReversedDepthKeepsRelativeResolution) {
  const float near_z = 1e-6f;
  float prev = 2.0f;
  for (float z = 2e-6f; z < 10.0f; z *= 1.5f) {
    const glm::vec4 c = shader::cube_face_clip(glm::vec3(z, 0.0f, 0.0f), 0, near_z);
    const float d = c.z / c.w;
    EXPECT_LT(d, prev) << z;
    EXPECT_GT(d, 0.0f) << z;
    const glm::vec4 c2 = shader::cube_face_clip(glm::vec3(z * (1.0f + 1e-5f), 0.0f, 0.0f), 0, near_z);
    EXPECT_LT(c2.z / c2.w, d) << "depths of z and z(1 + 1e-5) coincide at z = " << z;
    prev = d;
  }
}
