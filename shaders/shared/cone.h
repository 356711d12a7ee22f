// Uniform sampling of the cone of directions that a sphere subtends.
// docs/method.md section 9: 1 - cos(a) is formed as sin^2(a) / (1 + cos(a)) so
// that tiny cones keep their solid angle in float32 (never 0, so pdf != Inf).
#ifndef VSL_SHARED_CONE_H
#define VSL_SHARED_CONE_H

#include "shared/basis.h"
#include "shared/lang.h"

VSL_BEGIN

// 1 - cos(a) for sin^2(a) in [0, 1], without cancellation.
VSL_INLINE float cone_one_minus_cos(float sin2_a) {
  float s2 = clamp(sin2_a, 0.0f, 1.0f);
  return s2 / (1.0f + sqrt(1.0f - s2));
}

VSL_INLINE float cone_solid_angle(float sin2_a) {
  return 2.0f * float(VSL_PI) * cone_one_minus_cos(sin2_a);
}

// Whether unit w lies in the cone: 1 - cos(theta) <= 1 - cos(a), compared in
// the cancellation-free form |w - axis|^2 / 2 = 1 - cos(theta).
VSL_INLINE bool cone_contains(vec3 axis, float sin2_a, vec3 w) {
  vec3 d = w - axis;
  return 0.5f * dot(d, d) <= cone_one_minus_cos(sin2_a);
}

// A direction meant to be in the cone, made to satisfy cone_contains.
VSL_INLINE vec3 cone_rim_fix(vec3 axis, float sin2_a, vec3 w) {
  float omc_a = cone_one_minus_cos(sin2_a);
  // float32 rounding of w (~6e-8 per component) can put a sample at the rim
  // up to ~1e-7 sqrt(1 - cos a) (plus ~4e-7 relative) outside the cone in
  // 1 - cos(theta). Such a sample (~2e-5 of them for sin^2 a = 1e-6)
  // moves toward the axis by a fraction that shrinks 1 - cos(theta) several
  // times that much, or onto the axis in a cone narrower than float32
  // resolves.
  if (!cone_contains(axis, sin2_a, w)) {
    float lambda = min(1.0f, 4e-6f + 4e-7f * inversesqrt(max(omc_a, 1e-30f)));
    w = normalize(mix(w, axis, lambda));
    if (!cone_contains(axis, sin2_a, w)) w = axis;
  }
  return w;
}

// Uniform direction in the cone around unit `axis`; u in [0,1)^2.
// 1 - cos(theta) = u.x * (1 - cos a) exactly, and sin(theta) from
// (1 - cos)(1 + cos), so no step cancels. Every result satisfies
// cone_contains (the MIS in vsl.h relies on the two agreeing).
VSL_INLINE vec3 cone_sample(vec3 axis, float sin2_a, vec2 u) {
  float omc_a = cone_one_minus_cos(sin2_a);
  float omc = u.x * omc_a;
  float cos_t = 1.0f - omc;
  float sin_t = sqrt(max(omc * (2.0f - omc), 0.0f));
  float phi = 2.0f * float(VSL_PI) * u.y;
  vec3 t;
  vec3 b;
  orthonormal_basis(axis, t, b);
  vec3 w = normalize(t * (sin_t * cos(phi)) + b * (sin_t * sin(phi)) + axis * cos_t);
  return cone_rim_fix(axis, sin2_a, w);
}

VSL_INLINE float cone_pdf(float sin2_a) { return 1.0f / cone_solid_angle(sin2_a); }

VSL_END

#endif
