// The columns pass's per-tile light culling (shared/tile_cull.h): it must
// never reject a (tile, light) pair that any pixel of the tile would shade
// (columns.glsl's facing test, then vsl_facing or the light's own cosine),
// and it must reject the pairs it exists for: lights on the tile's own
// plane, behind it, or facing away from it. Random tiles of receivers
// (flat, tilted, curved, with spread normals) against random lights of
// every kind, each pair checked pixel by pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/random.h"
#include "shared/tile_cull.h"
#include "shared/vsl.h"

using namespace vsl::shader;
using vsl::Pcg32;

namespace {

struct Pixel {
  vec3 x, ng;
};

TileBounds bounds_of(const std::vector<Pixel>& px) {
  TileBounds b = tile_bounds_begin();
  for (const Pixel& p : px) tile_bounds_add(b, p.x, p.ng);
  tile_bounds_axis(b);
  for (const Pixel& p : px) tile_bounds_widen(b, p.ng);
  tile_bounds_finish(b);
  return b;
}

// What columns.glsl and the estimators decide per pixel: whether the pair
// can give anything. vsl: the VSL rule (vsl_facing), else a VPL's lobe.
bool pixel_may_receive(const Pixel& p, VslLight L, bool vsl) {
  const int kind = light_kind(L);
  const vec3 to_light = kind == VL_DIRECTIONAL ? -vec3(L.n_kind) : vec3(L.p_radius) - p.x;
  if (dot(p.ng, to_light) <= 0.0f) return false;
  if (!light_has_brdf(kind)) return true;
  if (vsl && L.p_radius.w > 0.0f) {
    Receiver r{};
    r.x = p.x;
    r.frame.n = p.ng;
    return vsl_facing(r, L);
  }
  return dot(vec3(L.n_kind), p.x - vec3(L.p_radius)) > 0.0f;
}

vec3 unit(Pcg32& rng) {
  const float z = 2.0f * rng.uniform() - 1.0f, phi = 6.2831853f * rng.uniform();
  const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
  return vec3(s * std::cos(phi), s * std::sin(phi), z);
}

vec3 tilted(vec3 n, float angle, Pcg32& rng) {
  vec3 t, b;
  orthonormal_basis(n, t, b);
  const float a = angle * std::sqrt(rng.uniform()), phi = 6.2831853f * rng.uniform();
  return normalize(n * std::cos(a) + (t * std::cos(phi) + b * std::sin(phi)) * std::sin(a));
}

// 64 receivers: a patch of a plane (normals spread by up to `spread`), or of
// a sphere (normals radial).
std::vector<Pixel> random_tile(Pcg32& rng, int shape) {
  const vec3 c(2.0f * rng.uniform() - 1.0f, 2.0f * rng.uniform() - 1.0f, 2.0f * rng.uniform() - 1.0f);
  const vec3 n = unit(rng);
  vec3 t, b;
  orthonormal_basis(n, t, b);
  const float size = 0.01f + 0.2f * rng.uniform();
  const float spread = shape == 0 ? 0.0f : 0.6f * rng.uniform();
  std::vector<Pixel> px;
  for (int i = 0; i < 64; ++i) {
    const float u = size * (rng.uniform() - 0.5f), v = size * (rng.uniform() - 0.5f);
    if (shape == 2) {  // a sphere of radius 0.3 about c - 0.3 n
      const vec3 d = normalize(n + (t * u + b * v) / 0.3f);
      px.push_back({c - 0.3f * n + 0.3f * d, d});
    } else {
      px.push_back({c + t * u + b * v, spread > 0.0f ? tilted(n, spread, rng) : n});
    }
  }
  return px;
}

VslLight light(vec3 p, vec3 n, int kind, float radius) {
  VslLight L{};
  L.p_radius = vec4(p, radius);
  L.n_kind = vec4(n, float(kind));
  return L;
}

TEST(TileCull, NeverRejectsAPairAPixelWouldShade) {
  Pcg32 rng(17, 5);
  int pairs = 0, culled = 0, wrongly = 0;
  for (int tile = 0; tile < 600; ++tile) {
    const std::vector<Pixel> px = random_tile(rng, tile % 3);
    const TileBounds b = bounds_of(px);
    for (int l = 0; l < 60; ++l) {
      const int kind = int(rng.uniform() * 5.0f) % 5;
      vec3 p(2.0f * rng.uniform() - 1.0f, 2.0f * rng.uniform() - 1.0f, 2.0f * rng.uniform() - 1.0f);
      vec3 n = unit(rng);
      // A third of them on the tile's own surface, facing along its normals.
      if (l % 3 == 0) {
        const Pixel& q = px[std::size_t(rng.uniform() * 63.0f)];
        p = q.x + (vec3(b.hi) - vec3(b.lo)) * (rng.uniform() - 0.5f) * 2.0f;
        n = q.ng;
      }
      const float radius = rng.uniform() < 0.2f ? 0.0f : 0.05f * rng.uniform();
      const VslLight L = light(p, n, kind, radius);
      for (bool vsl : {true, false}) {
        const float margin = vsl && radius > 0.0f ? float(VSL_FACING_MARGIN) : 0.0f;
        bool any = false;
        for (const Pixel& q : px) any = any || pixel_may_receive(q, L, vsl);
        const bool kept = tile_may_receive(b, L, margin);
        ++pairs;
        culled += kept ? 0 : 1;
        wrongly += (any && !kept) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(wrongly, 0) << "of " << pairs;
  // Not vacuous: about half the random pairs face away one way or the other.
  EXPECT_GT(culled, pairs / 5) << "of " << pairs;
}

TEST(TileCull, RejectsLightsOnBehindAndFacingAwayFromTheTile) {
  std::vector<Pixel> floor;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) floor.push_back({vec3(0.1f * float(i), 0.0f, 0.1f * float(j)), vec3(0, 1, 0)});
  const TileBounds b = bounds_of(floor);
  EXPECT_EQ(b.lo.w, 64.0f);
  EXPECT_LT(b.cone.w, 1e-3f);  // flat: the cone is the normal
  const float m = float(VSL_FACING_MARGIN);
  // On the floor beside the tile, facing up: vsl_facing fails for every pixel.
  EXPECT_FALSE(tile_may_receive(b, light(vec3(2.0f, 0.0f, 0.3f), vec3(0, 1, 0), VL_SURFACE, 0.05f), m));
  // Under the floor, any kind: behind every receiver.
  for (int kind : {VL_SURFACE, VL_AREA, VL_POINT, VL_SPOT})
    EXPECT_FALSE(tile_may_receive(b, light(vec3(0.3f, -0.5f, 0.3f), vec3(0, 1, 0), kind, 0.05f), m)) << kind;
  // Above, but facing up (away from the floor).
  EXPECT_FALSE(tile_may_receive(b, light(vec3(0.3f, 1.0f, 0.3f), vec3(0, 1, 0), VL_SURFACE, 0.05f), m));
  // A sun shining upward.
  EXPECT_FALSE(tile_may_receive(b, light(vec3(0.0f), vec3(0, 1, 0), VL_DIRECTIONAL, 0.0f), m));
  // Kept: above and facing down, a point light above, a sun from above, a
  // wall light facing into the room.
  EXPECT_TRUE(tile_may_receive(b, light(vec3(0.3f, 1.0f, 0.3f), vec3(0, -1, 0), VL_SURFACE, 0.05f), m));
  EXPECT_TRUE(tile_may_receive(b, light(vec3(0.3f, 1.0f, 0.3f), vec3(0, 1, 0), VL_POINT, 0.0f), m));
  EXPECT_TRUE(tile_may_receive(b, light(vec3(0.0f), normalize(vec3(0.3f, -1.0f, 0.0f)), VL_DIRECTIONAL, 0.0f), m));
  EXPECT_TRUE(tile_may_receive(b, light(vec3(-1.0f, 0.5f, 0.3f), vec3(1, 0, 0), VL_SURFACE, 0.05f), m));
  // 1 cm over the tile's middle, its plane tilted to clip the far edge
  // x = 0.7 by 1.2 margins (vsl_facing passes there): kept, though a margin
  // taken at the farthest distance would cull it.
  const VslLight edge = light(vec3(0.35f, 0.01f, 0.35f), normalize(vec3(0.0298f, 1.0f, 0.0f)), VL_SURFACE, 0.05f);
  bool edge_pixel = false;
  for (const Pixel& q : floor) edge_pixel = edge_pixel || pixel_may_receive(q, edge, true);
  EXPECT_TRUE(edge_pixel);
  EXPECT_TRUE(tile_may_receive(b, edge, m));
  // A tile with no receivers takes nothing.
  EXPECT_FALSE(tile_may_receive(bounds_of({}), light(vec3(0.3f, 1.0f, 0.3f), vec3(0, -1, 0), VL_POINT, 0.0f), m));
}

}  // namespace
