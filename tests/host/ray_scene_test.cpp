// RayScene: hits, surface points, and ray origins that never re-hit their own
// surface yet still reach a close parallel one, at scene scales 1e-3 to 1e4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/random.h"
#include "host/ray_scene.h"
#include "host_scenes.h"

using namespace vsl;
using namespace vsl::host_test;

namespace {

constexpr float kPi = 3.14159265f;

// Uniform direction in the hemisphere about unit n with cos >= cos_min.
glm::vec3 hemisphere(const glm::vec3& n, Pcg32& rng, float cos_min = 0.0f) {
  const float z = cos_min + (1.0f - cos_min) * rng.uniform();
  const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  const float phi = 2.0f * kPi * rng.uniform();
  const glm::vec3 a = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  const glm::vec3 t = glm::normalize(glm::cross(n, a));
  const glm::vec3 b = glm::cross(n, t);
  return glm::normalize(t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + n * z);
}

// Within about 0.6 degrees of the tangent plane of unit n, above it.
glm::vec3 grazing(const glm::vec3& n, Pcg32& rng) {
  const glm::vec3 h = hemisphere(n, rng);
  glm::vec3 t = h - n * glm::dot(h, n);
  t = glm::length(t) > 1e-6f ? glm::normalize(t) : glm::normalize(glm::cross(n, glm::vec3(0.6f, 0.8f, 0.0f)));
  return glm::normalize(t + n * (1e-4f + 0.01f * rng.uniform()));
}

// Barycentrics (u, v) on a triangle; a third of them within 1e-6 of an edge
// or a corner, where self-intersection is likeliest.
glm::vec2 barycentric(Pcg32& rng) {
  float u = rng.uniform(), v = rng.uniform();
  if (u + v > 1.0f) {
    u = 1.0f - u;
    v = 1.0f - v;
  }
  const float pick = rng.uniform();
  if (pick < 0.1f) u = 1e-6f * rng.uniform();
  else if (pick < 0.2f) v = 1e-6f * rng.uniform();
  else if (pick < 0.3f) v = std::max(0.0f, 1.0f - u - 1e-6f * rng.uniform());
  return {u, v};
}

glm::vec3 front_normal(const Scene& s, std::uint32_t tri) {
  const glm::vec3 a = s.vertices[s.indices[3 * tri]].position;
  const glm::vec3 b = s.vertices[s.indices[3 * tri + 1]].position;
  const glm::vec3 c = s.vertices[s.indices[3 * tri + 2]].position;
  return glm::normalize(glm::cross(b - a, c - a));
}

// A Cornell-sized room with a floating block, scaled, optionally rotated.
Scene cornell_like(float scale, bool rotated) {
  Scene s;
  s.materials.push_back(lambert(0.5f));
  Placement P;
  P.M = (rotated ? rotation(0.3f, 1.1f, -0.7f) : glm::mat3(1.0f)) * scale;
  P.offset = rotated ? glm::vec3(0.2f, -0.1f, 0.35f) * scale : glm::vec3(0.0f);
  add_box(s, {-0.556f, 0.0f, -0.559f}, {0.0f, 0.548f, 0.0f}, 0, P, true);
  add_box(s, {-0.4f, 0.05f, -0.4f}, {-0.2f, 0.3f, -0.15f}, 0, P, false);
  return s;
}

const float kScales[] = {1e-3f, 1.0f, 1e4f};

}  // namespace

TEST(HostRayScene, HitReportsTriangleDistanceAndBarycentrics) {
  Scene s;
  s.materials.push_back(lambert(0.5f));
  add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
  add_triangle(s, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}, 0);
  const RayScene rays(s);
  EXPECT_EQ(rays.triangle_count(), 2u);
  Hit h;
  ASSERT_TRUE(rays.intersect({0.25f, 0.5f, 5.0f}, {0, 0, -1}, INFINITY, h));
  EXPECT_EQ(h.triangle, 1u);
  EXPECT_NEAR(h.t, 3.0f, 1e-6f);
  EXPECT_NEAR(h.u, 0.25f, 1e-6f);
  EXPECT_NEAR(h.v, 0.5f, 1e-6f);
  EXPECT_FALSE(rays.intersect({0.25f, 0.5f, 5.0f}, {0, 0, -1}, 2.9f, h));
  EXPECT_TRUE(rays.occluded({0.25f, 0.5f, 5.0f}, {0, 0, -1}, 3.1f));
  EXPECT_FALSE(rays.occluded({0.25f, 0.5f, 5.0f}, {0, 0, -1}, 2.9f));
  EXPECT_FALSE(rays.occluded({0.75f, 0.75f, 5.0f}, {0, 0, -1}, INFINITY));  // misses both

  const SurfacePoint front = surface_at(s, h, {0, 0, -1});
  EXPECT_TRUE(front.front);
  EXPECT_EQ(front.material, 0);
  EXPECT_NEAR(glm::length(front.p - glm::vec3(0.25f, 0.5f, 2.0f)), 0.0f, 1e-6f);
  EXPECT_NEAR(front.ng.z, 1.0f, 1e-6f);
  EXPECT_NEAR(front.ns.z, 1.0f, 1e-6f);

  ASSERT_TRUE(rays.intersect({0.25f, 0.5f, 1.0f}, {0, 0, 1}, INFINITY, h));
  const SurfacePoint back = surface_at(s, h, {0, 0, 1});
  EXPECT_FALSE(back.front);
  EXPECT_NEAR(back.ng.z, -1.0f, 1e-6f);  // toward where the ray came from
  EXPECT_NEAR(back.ns.z, -1.0f, 1e-6f);
}

TEST(HostRayScene, ShadingNormalFallsBackAndFollowsTheGeometricSide) {
  Scene s;
  s.materials.push_back(lambert(0.5f));
  add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
  add_triangle(s, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, 0);
  for (int k = 0; k < 3; ++k) s.vertices[std::size_t(k)].normal = glm::vec3(0.0f);  // degenerate
  for (int k = 3; k < 6; ++k) s.vertices[std::size_t(k)].normal = glm::vec3(0, 0, -1);  // inverted
  s.vertices[0].normal = glm::vec3(NAN);
  Hit h{1.0f, 0, 0.2f, 0.2f};
  const SurfacePoint a = surface_at(s, h, {0, 0, -1});
  EXPECT_EQ(a.ns, a.ng);
  h.triangle = 1;
  const SurfacePoint b = surface_at(s, h, {0, 0, -1});
  EXPECT_TRUE(b.front);
  EXPECT_NEAR(b.ns.z, 1.0f, 1e-6f);
}

TEST(HostRayScene, BadIndicesThrow) {
  Scene s;
  s.materials.push_back(lambert(0.5f));
  add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
  s.indices[2] = 7;
  EXPECT_THROW(RayScene{s}, Error);
  s.indices.pop_back();
  EXPECT_THROW(RayScene{s}, Error);
}

TEST(HostRayScene, MaterialOfTriangleFindsItsPrimitive) {
  Scene s;
  s.materials = {lambert(0.1f), lambert(0.2f), lambert(0.3f)};
  add_triangle(s, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 2);
  add_triangle(s, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, 2);
  add_triangle(s, {0, 0, 2}, {1, 0, 2}, {0, 1, 2}, 0);
  EXPECT_EQ(material_of_triangle(s, 0), 2);
  EXPECT_EQ(material_of_triangle(s, 1), 2);
  EXPECT_EQ(material_of_triangle(s, 2), 0);
  EXPECT_EQ(material_of_triangle(s, 3), -1);
  std::swap(s.primitives[0], s.primitives[1]);  // out of order still works
  EXPECT_EQ(material_of_triangle(s, 2), 0);
  EXPECT_EQ(material_of_triangle(s, 0), 2);
}

TEST(HostRayScene, OffsetHasThePublishedSizeAlongTheNormal) {
  // 256 ULPs of the largest coordinate (2 here: 256 * 2^-22), along n only.
  const glm::vec3 n(0.6f, 0.0f, -0.8f);
  const glm::vec3 o = offset_ray_origin({1.0f, 0.0f, -2.0f}, n);
  const float e = 256.0f * std::ldexp(1.0f, -22);
  EXPECT_FLOAT_EQ(o.x, 1.0f + 0.6f * e);
  EXPECT_EQ(o.y, 0.0f);
  EXPECT_FLOAT_EQ(o.z, -2.0f - 0.8f * e);
  // Near the origin: the absolute floor 1/65536, relative to the magnitude.
  const glm::vec3 z = offset_ray_origin({0.01f, -0.02f, 0.0f}, {0.0f, 0.0f, 1.0f});
  EXPECT_EQ(z.x, 0.01f);
  EXPECT_EQ(z.z, 1.0f / 65536.0f);
  const glm::vec3 m = offset_ray_origin({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, 1e-3f);
  EXPECT_FLOAT_EQ(m.z, 1e-3f / 65536.0f);
}

TEST(HostRayScene, OffsetRaysNeverRehitTheirSurfaceAtAnyScale) {
  for (float scale : kScales) {
    for (bool rotated : {false, true}) {
      SCOPED_TRACE(testing::Message() << "scale " << scale << (rotated ? " rotated" : ""));
      const Scene s = cornell_like(scale, rotated);
      const RayScene rays(s);
      Pcg32 rng(11, std::uint64_t(rotated) + 2);
      int rehits = 0, total = 0, misses = 0, edge_total = 0, edge_misses = 0;
      for (std::uint32_t tri = 0; tri < s.triangle_count(); ++tri) {
        const glm::vec3 nf = front_normal(s, tri);
        for (int i = 0; i < 400; ++i) {
          const glm::vec2 b = barycentric(rng);
          const bool at_edge = std::min(std::min(b.x, b.y), 1.0f - b.x - b.y) < 1e-5f;
          const SurfacePoint sp = surface_at(s, Hit{1.0f, tri, b.x, b.y}, -nf);
          const glm::vec3 o = offset_ray_origin(sp.p, sp.ng, sp.magnitude);
          // Half uniform, half grazing (within ~0.6 degrees of the surface).
          const glm::vec3 d = i % 2 ? hemisphere(sp.ng, rng) : grazing(sp.ng, rng);
          ++(at_edge ? edge_total : total);
          Hit h;
          // Every ray leaves a closed room, so it must hit something else.
          if (!rays.intersect(o, d, INFINITY, h)) {
            ++(at_edge ? edge_misses : misses);
            continue;
          }
          if (h.triangle / 2 == tri / 2) ++rehits;  // the same face (quad)
        }
      }
      EXPECT_EQ(rehits, 0) << "of " << total + edge_total;
      EXPECT_EQ(misses, 0) << "of " << total;
      // Points within 1e-5 (barycentric) of an edge, rounded to just outside
      // the adjacent wall of a rotated room, can let a grazing ray out
      // through the corner: measured 0 axis-aligned, ~0.2% rotated.
      EXPECT_LE(edge_misses, edge_total / 100) << "of " << edge_total;
      std::printf("[ offsets  ] scale %g%s: %d edge escapes of %d edge rays\n", double(scale),
                  rotated ? " rotated" : "", edge_misses, edge_total);
    }
  }
}

TEST(HostRayScene, OffsetRaysStillHitACloseParallelSurface) {
  for (float scale : kScales) {
    for (bool rotated : {false, true}) {
      SCOPED_TRACE(testing::Message() << "scale " << scale << (rotated ? " rotated" : ""));
      // Two unit plates 1e-4 apart facing each other, scaled and placed away
      // from the origin (so coordinates are of order `scale`).
      Scene s;
      s.materials.push_back(lambert(0.5f));
      Placement P;
      P.M = (rotated ? rotation(-0.4f, 0.8f, 2.1f) : glm::mat3(1.0f)) * scale;
      P.offset = glm::vec3(0.3f, 0.2f, 0.1f) * scale;
      const float gap = 1e-4f;
      add_quad(s, P({0, 0, 0}), P({1, 0, 0}), P({1, 1, 0}), P({0, 1, 0}), 0);      // faces +z
      add_quad(s, P({0, 0, gap}), P({0, 1, gap}), P({1, 1, gap}), P({1, 0, gap}), 0);  // faces -z
      const RayScene rays(s);
      Pcg32 rng(5, std::uint64_t(rotated));
      int wrong = 0;
      for (int i = 0; i < 20000; ++i) {
        const bool up = i % 2 == 0;
        // A point in the middle of one plate, found by a ray as the tracer does.
        const glm::vec2 q(0.3f + 0.4f * rng.uniform(), 0.3f + 0.4f * rng.uniform());
        const glm::vec3 n_world = glm::normalize(P.M * glm::vec3(0, 0, 1));
        const glm::vec3 target = P(glm::vec3(q, up ? 0.0f : gap));
        const glm::vec3 from = target + (up ? 1.0f : -1.0f) * n_world * (0.5f * gap * scale);
        Hit h;
        if (!rays.intersect(from, glm::normalize(target - from), INFINITY, h)) {
          ++wrong;
          continue;
        }
        const SurfacePoint sp = surface_at(s, h, glm::normalize(target - from));
        const glm::vec3 o = offset_ray_origin(sp.p, sp.ng, sp.magnitude);
        // Not steeper than 87 degrees from the normal, so the other plate is
        // reached within its extent.
        const glm::vec3 d = hemisphere(sp.ng, rng, 0.05f);
        Hit h2;
        if (!rays.intersect(o, d, INFINITY, h2) || h2.triangle / 2 == h.triangle / 2) ++wrong;
      }
      EXPECT_EQ(wrong, 0);
    }
  }
}
