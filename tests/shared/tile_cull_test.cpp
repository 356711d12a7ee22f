// The columns pass's per-tile light culling (shared/tile_cull.h): it must
// never reject a (tile, light) pair that any pixel of the tile would shade
// (columns.glsl's facing test, then vsl_facing or the light's own cosine),
// and it must reject the pairs it exists for: lights on the tile's own
// plane, behind it, or facing away from it. Random tiles of receivers
// (flat, tilted, curved, with spread normals) against random lights of
// every kind, each pair checked pixel by pixel. And the cone-only flag: a
// pair it marks must take vsl_contribution's cone-only path at every pixel,
// so that the columns' lean loop gives what the full one would.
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
  float lobe = 2.0f * float(VSL_PI);  // lobe_solid_angle of its BRDF
};

TileBounds bounds_of(const std::vector<Pixel>& px) {
  TileBounds b = tile_bounds_begin();
  for (const Pixel& p : px) {
    tile_bounds_add(b, p.x, p.ng);
    tile_bounds_add_any(b, p.x, p.lobe);
  }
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

// A glTF material: rough or sharp, dielectric or metal, sometimes without a
// specular lobe at all.
BrdfParams random_brdf(Pcg32& rng) {
  const float roughness = rng.uniform() < 0.3f ? 0.02f + 0.1f * rng.uniform() : rng.uniform();
  const float metallic = rng.uniform() < 0.3f ? 1.0f : (rng.uniform() < 0.5f ? 0.0f : rng.uniform());
  const float specular = rng.uniform() < 0.1f ? 0.0f : 1.0f;
  return make_brdf_params(vec3(0.7f), metallic, roughness, 0.0f, 1.5f, specular, vec3(1.0f));
}

// A light's own random BRDF, packed as light_eval reads it.
void give_random_brdf(VslLight& L, Pcg32& rng) {
  const BrdfParams lb = random_brdf(rng);
  L.base = vec4(lb.base_color, 0.0f);
  L.w_in = vec4(L.n_kind.x, L.n_kind.y, L.n_kind.z, lb.metallic);
  L.phi = vec4(1.0f, 1.0f, 1.0f, std::sqrt(lb.alpha_b));
  L.specular = vec4(1.0f, 1.0f, 1.0f, lb.dielectric_f90);
  L.extra = vec4(1.5f, 1.0f, 1.0f, 1.0f);
  L.tangent = vec4(normalize(cross(vec3(L.n_kind), vec3(0.3f, 0.5f, 0.8f))), 0.0f);
}

TEST(TileCull, ConeOnlyPairsTakeTheConeOnlyPathAtEveryPixel) {
  Pcg32 rng(23, 9);
  int pairs = 0, cone = 0, balance = 0, could = 0, wrong = 0, differ = 0;
  for (int tile = 0; tile < 300; ++tile) {
    std::vector<Pixel> px = random_tile(rng, tile % 3);
    // One material per tile, as most screen tiles are, or one per pixel.
    const bool mixed = tile % 4 == 0;
    std::vector<BrdfParams> brdf;
    const BrdfParams one = random_brdf(rng);
    for (Pixel& q : px) {
      brdf.push_back(mixed ? random_brdf(rng) : one);
      q.lobe = lobe_solid_angle(brdf.back());
    }
    const TileBounds b = bounds_of(px);
    const vec3 centre = 0.5f * (vec3(b.lo) + vec3(b.hi));
    for (int l = 0; l < 40; ++l) {
      const int kind = int(rng.uniform() * 5.0f) % 5;
      // From inside the sphere's reach to far off, on the receivers' side.
      const float dist = 0.02f * std::pow(200.0f, rng.uniform());
      const vec3 p = centre + dist * normalize(px[0].ng + 0.8f * unit(rng));
      const float radius = rng.uniform() < 0.1f ? 0.0f : 0.05f * rng.uniform();
      VslLight L = light(p, normalize(centre - p + 0.3f * dist * unit(rng)), kind, radius);
      give_random_brdf(L, rng);
      const LightEval e = light_eval(L);
      const bool flagged = tile_cone_only(b, L, lobe_solid_angle(light_brdf(L)));
      bool any_balance = false;
      for (std::size_t i = 0; i < px.size(); ++i) {
        Receiver r{};
        r.x = px[i].x;
        r.brdf = brdf[i];
        r.frame = make_frame(px[i].ng, vec3(0.3f, 0.5f, 0.8f), 1.0f, 0.0f);
        r.w_o = normalize(px[i].ng + 0.5f * unit(rng));
        vec3 axis;
        const float sin2 = vsl_cone(r, L, axis);
        const bool sphere = kind != VL_DIRECTIONAL && radius > 0.0f;
        const bool bal = sphere && vsl_balance(lobe_solid_angle(r.brdf), e, sin2);
        any_balance = any_balance || bal;
        if (!flagged) continue;
        wrong += bal ? 1 : 0;
        // The lean path's value is the full one's, bit for bit.
        const uint32_t n = vsl_sample_count(r, e, sin2, 1.0f);
        const LobeSampler lx = receiver_lobe(r);
        const vec3 lean = vsl_contribution(r, lx, e, n, 77u + uint32_t(i), false, true);
        const vec3 full = vsl_contribution(r, lx, e, n, 77u + uint32_t(i), false, false);
        differ += (lean.x != full.x || lean.y != full.y || lean.z != full.z) ? 1 : 0;
      }
      ++pairs;
      cone += flagged ? 1 : 0;
      balance += any_balance ? 1 : 0;
      could += any_balance ? 0 : 1;
    }
  }
  EXPECT_EQ(wrong, 0) << "pixels of flagged pairs that combine the strategies";
  EXPECT_EQ(differ, 0);
  // Not vacuous either way, and not needlessly strict: most of the pairs
  // that could go the lean way do.
  EXPECT_GT(cone, pairs / 5) << "of " << pairs;
  EXPECT_GT(balance, pairs / 5) << "of " << pairs;
  EXPECT_GT(cone, could * 6 / 10) << "of " << could << " whose pixels are all cone-only";
  std::printf("%d pairs: %d flagged cone-only, %d with no balance-heuristic pixel, %d with some\n", pairs, cone,
              could, balance);
}

// The balance heuristic runs exactly where a BRDF strategy does: never
// with the cone's samples alone (the same value as the lean loop's, at the
// full loop's cost), and never cone-only where a lobe narrow enough to
// sample would have lowered the variance.
TEST(TileCull, BalanceHeuristicExactlyWhereABrdfStrategyRuns) {
  Pcg32 rng(41, 3);
  int sphere_pairs = 0, balanced = 0, alone = 0, dropped = 0;
  for (int t = 0; t < 400; ++t) {
    std::vector<Pixel> px = random_tile(rng, t % 3);
    const vec3 centre = px[0].x;
    const int kind = int(rng.uniform() * 5.0f) % 5;
    const float dist = 0.02f * std::pow(200.0f, rng.uniform());
    const vec3 p = centre + dist * normalize(px[0].ng + 0.8f * unit(rng));
    VslLight L = light(p, normalize(centre - p + 0.3f * dist * unit(rng)), kind, 0.05f * rng.uniform() + 1e-3f);
    give_random_brdf(L, rng);
    const LightEval e = light_eval(L);
    if (kind == VL_DIRECTIONAL) continue;
    for (const Pixel& q : px) {
      Receiver r{};
      r.x = q.x;
      r.brdf = random_brdf(rng);
      r.frame = make_frame(q.ng, vec3(0.3f, 0.5f, 0.8f), 1.0f, 0.0f);
      r.w_o = normalize(q.ng + 0.5f * unit(rng));
      vec3 axis;
      const float sin2 = vsl_cone(r, L, axis);
      if (!(sin2 > float(VSL_FAR_SIN2))) continue;
      ++sphere_pairs;
      // vsl_contribution's own tests for each strategy.
      const float omega = cone_solid_angle(sin2);
      const bool use_x = omega * float(VSL_STRATEGY_WIDTH) >= receiver_lobe(r).width;
      const bool use_p = light_has_brdf(e.kind) && omega * float(VSL_STRATEGY_WIDTH) >= lobe_solid_angle(e.brdf);
      const bool bal = vsl_balance(receiver_lobe(r).width, e, sin2);
      balanced += bal ? 1 : 0;
      alone += bal && !use_x && !use_p ? 1 : 0;
      dropped += !bal && (use_x || use_p) ? 1 : 0;
    }
  }
  EXPECT_EQ(alone, 0) << "pairs combining the strategies with the cone's alone, of " << sphere_pairs;
  EXPECT_EQ(dropped, 0) << "cone-only pairs that a BRDF strategy would have served, of " << sphere_pairs;
  // Both kinds occur.
  EXPECT_GT(balanced, sphere_pairs / 10) << "of " << sphere_pairs;
  EXPECT_LT(balanced, sphere_pairs * 9 / 10) << "of " << sphere_pairs;
}

}  // namespace
