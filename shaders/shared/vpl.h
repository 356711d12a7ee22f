// The virtual point light (docs/method.md section 1): Phi F(w) / d^2, with the
// baselines' options: diffuse-only emission and a clamp on the result.
#ifndef VSL_SHARED_VPL_H
#define VSL_SHARED_VPL_H

#include "shared/light.h"

VSL_BEGIN

// clamp_max <= 0 disables the clamp. The clamp scales the whole RGB value
// so that its largest channel is at most clamp_max (hue is kept). Visibility
// is the caller's (shadow map or ray).
VSL_INLINE vec3 vpl_contribution(Receiver r, LightEval e, bool diffuse_only, float clamp_max) {
  VslLight L = e.L;
  vec3 phi = vec3(L.phi);
  if (light_kind(L) == VL_DIRECTIONAL) {
    // Parallel light: Phi spread over a disk of radius extra.w.
    vec3 w = -vec3(L.n_kind);
    float cx = dot(r.frame.n, w);
    if (cx <= 0.0f) return vec3(0.0f);
    float disk = float(VSL_PI) * L.extra.w * L.extra.w;
    vec3 c = phi / max(disk, 1e-30f) * brdf_eval(r.brdf, r.frame, r.w_o, w) * cx;
    return c;
  }
  vec3 d = vec3(L.p_radius) - r.x;
  float d2 = dot(d, d);
  if (d2 <= 0.0f) return vec3(0.0f);
  vec3 w = d * inversesqrt(d2);
  vec3 c = phi * light_integrand(r, e, w, diffuse_only) / d2;
  if (clamp_max > 0.0f) {
    float m = max3(c);
    if (m > clamp_max) c *= clamp_max / m;
  }
  return c;
}

VSL_INLINE vec3 vpl_contribution(Receiver r, VslLight L, bool diffuse_only, float clamp_max) {
  return vpl_contribution(r, light_eval(L), diffuse_only, clamp_max);
}

VSL_END

#endif
