// Per-tile light culling for the columns pass: a screen tile's receivers
// bounded by a box of positions, a cone of geometric normals and their
// narrowest BRDF lobe, and two conservative tests per virtual light:
//   - whether any of them can take light from it. A (tile, light) pair it
//     rejects is one where every pixel of the tile would have skipped the
//     light (columns.glsl's facing test) or got zero from it (vsl_facing, or
//     the light's own cosine), so leaving it out of the shading loop changes
//     no sum. On a CPU driver a skipped light saves its whole loop trip,
//     which masking within the loop does not (lang.h);
//   - whether every one of them takes the VSL's cone-only path for it (no
//     balance heuristic: vsl_contribution). Such pairs are shaded by a loop
//     whose code has no BRDF strategies, which on a CPU driver costs about
//     half of the full one (docs/bench.md).
#ifndef VSL_SHARED_TILE_CULL_H
#define VSL_SHARED_TILE_CULL_H

#include "shared/config.h"
#include "shared/light.h"
#include "shared/vsl.h"

VSL_BEGIN

struct TileBounds {
  vec4 lo;    // xyz: the receivers' smallest coordinates; w: receivers in the tile (0: none)
  vec4 hi;    // xyz: their largest
  vec4 cone;  // xyz: unit axis of their geometric normals; w: sin of the cone's half-angle (> 1: no bound)
  // For the cone-only test, every receiver of the whole tile, also outside a
  // --crop window (whose edge would otherwise give a tile's pixels other
  // masks than the whole image's, and the columns' sums another order):
  vec4 all_lo;  // xyz: their smallest coordinates; w: the narrowest lobe_solid_angle (shared/vsl.h)
  vec4 all_hi;  // xyz: their largest
};

// Building a tile's bounds: begin, add each receiver, take the axis, widen
// the cone by each receiver's normal, finish (tile_bounds.comp; two passes
// over the receivers, as the cone's width needs its axis).
VSL_INLINE TileBounds tile_bounds_begin() {
  TileBounds b;
  b.lo = vec4(3.4e38f, 3.4e38f, 3.4e38f, 0.0f);
  b.hi = vec4(-3.4e38f, -3.4e38f, -3.4e38f, 0.0f);
  b.cone = vec4(0.0f);
  b.all_lo = vec4(3.4e38f, 3.4e38f, 3.4e38f, 3.4e38f);
  b.all_hi = vec4(-3.4e38f, -3.4e38f, -3.4e38f, 0.0f);
  return b;
}

// A receiver of the --crop window.
VSL_INLINE void tile_bounds_add(INOUT(TileBounds) b, vec3 x, vec3 ng) {
  b.lo = vec4(min(vec3(b.lo), x), b.lo.w + 1.0f);
  b.hi = vec4(max(vec3(b.hi), x), 0.0f);
  b.cone = vec4(vec3(b.cone) + normalize(ng), 0.0f);
}

// A receiver of the whole tile, in the window or not; lobe: its lobe_solid_angle.
VSL_INLINE void tile_bounds_add_any(INOUT(TileBounds) b, vec3 x, float lobe) {
  b.all_lo = vec4(min(vec3(b.all_lo), x), min(b.all_lo.w, lobe));
  b.all_hi = vec4(max(vec3(b.all_hi), x), 0.0f);
}

// cone.w holds the smallest cosine to the axis until tile_bounds_finish;
// 2 marks normals too spread to have an axis.
VSL_INLINE void tile_bounds_axis(INOUT(TileBounds) b) {
  float len = length(vec3(b.cone));
  if (b.lo.w > 0.0f && len > 1e-3f * b.lo.w) b.cone = vec4(vec3(b.cone) / len, 1.0f);
  else b.cone = vec4(0.0f, 0.0f, 1.0f, 2.0f);
}

VSL_INLINE void tile_bounds_widen(INOUT(TileBounds) b, vec3 ng) {
  if (b.cone.w <= 1.0f) b.cone.w = min(b.cone.w, dot(normalize(ng), vec3(b.cone)));
}

// The cone's half-angle as its sine, with slack for the rounding of the
// axis and the dots; none (2) past about 90 degrees.
VSL_INLINE void tile_bounds_finish(INOUT(TileBounds) b) {
  float c = b.cone.w;
  b.cone.w = c <= 1.0f && c > 1e-3f ? sqrt(max(1.0f - c * c, 0.0f)) + 1e-4f : 2.0f;
}

// The box's support: max over x in [lo, hi] of dot(d, x).
VSL_INLINE float box_support(vec3 lo, vec3 hi, vec3 d) {
  return max(d.x * lo.x, d.x * hi.x) + max(d.y * lo.y, d.y * hi.y) + max(d.z * lo.z, d.z * hi.z);
}

// Whether any receiver of the tile may take light from L. facing_margin:
// vsl_facing's margin where the VSL rule applies (a VSL with r > 0), else 0
// (a VPL's lobe is zero behind its surface too).
VSL_INLINE bool tile_may_receive(TileBounds t, VslLight L, float facing_margin) {
  if (!(t.lo.w > 0.0f)) return false;
  vec3 lo = vec3(t.lo);
  vec3 hi = vec3(t.hi);
  vec3 a = vec3(t.cone);
  float sin_t = t.cone.w;
  int kind = light_kind(L);
  vec3 p = vec3(L.p_radius);
  vec3 ext = max(abs(p - lo), abs(p - hi));
  float far = length(ext);  // the farthest receiver's distance, bounded
  // The receiver's side: dot(ng, p - x) <= 0 for every x in the box and ng in
  // the cone. For unit ng within angle t of a, and dot(a, v) <= 0:
  // dot(ng, v) <= cos t dot(a, v) + sin t |v|. Past a right angle, no bound.
  if (sin_t <= 1.0f) {
    float cos_t = sqrt(max(1.0f - sin_t * sin_t, 0.0f));
    float lead;  // max over the box of dot(a, p - x)
    float reach; // max over the box of |p - x|
    if (kind == VL_DIRECTIONAL) {
      lead = -dot(a, vec3(L.n_kind));
      reach = 1.0f;
    } else {
      lead = dot(a, p) - (-box_support(lo, hi, -a));
      reach = far;
    }
    // A relative slack, so that rounding of either side never culls a pair
    // the per-pixel test would keep.
    if (lead <= 0.0f && cos_t * lead + sin_t * reach < -1e-5f * reach) return false;
  }
  // The light's side, for lights with a surface: dot(n_p, x - p) <= margin |x - p|
  // for every x (vsl_facing fails, or the lobe's cosine is <= 0).
  if (light_has_brdf(kind)) {
    vec3 n = vec3(L.n_kind);
    float near_d = length(p - clamp(p, lo, hi));
    float lead = box_support(lo, hi, n) - dot(n, p);
    if (lead < facing_margin * near_d - 1e-6f * far) return false;
  }
  return true;
}

// Whether every receiver of the whole tile takes vsl_contribution's cone-only
// path for L (no balance heuristic): the cone from the box's nearest point is the
// widest any receiver sees, and it must be narrower than VSL_CONE_ONLY times
// the narrowest lobe, the receivers' or (vsl_lobe_min) a surface light's.
// light_lobe: lobe_solid_angle(light_brdf(L)). The slack keeps rounding of
// either side from sending a balance-heuristic pair down the cone-only path.
VSL_INLINE bool tile_cone_only(TileBounds t, VslLight L, float light_lobe) {
  int kind = light_kind(L);
  float radius = L.p_radius.w;
  // One direction, whatever the receiver: a parallel light and a VPL.
  if (kind == VL_DIRECTIONAL || !(radius > 0.0f)) return true;
  vec3 p = vec3(L.p_radius);
  vec3 d = p - clamp(p, vec3(t.all_lo), vec3(t.all_hi));
  float d2 = dot(d, d);
  float r2 = radius * radius;
  float sin2 = d2 <= r2 ? 1.0f : r2 / d2;
  float lobe = kind == VL_SURFACE ? min(t.all_lo.w, light_lobe) : t.all_lo.w;
  return cone_solid_angle(sin2) * 1.001f < float(VSL_CONE_ONLY) * lobe;
}

VSL_END

#endif
