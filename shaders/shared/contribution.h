// One light's contribution at a receiver for a many-light method, without
// visibility, and the sample stream it draws from: the columns, the rows
// (host and GPU) and the CPU gather all call this one function.
#ifndef VSL_SHARED_CONTRIBUTION_H
#define VSL_SHARED_CONTRIBUTION_H

#include "shared/random.h"
#include "shared/types.h"
#include "shared/vsl.h"

VSL_BEGIN

// The stream of light j at point (or pixel) i for a seed.
VSL_INLINE uint light_stream(uint point, uint light, uint seed) {
  return hash_combine(hash_combine(point, light), seed);
}

// method: METHOD_VSL, METHOD_VPL or METHOD_VPL_CLAMPED (shared/types.h);
// e: light_eval(e.L), or its unpacked form (the same values); lx:
// receiver_lobe(r), which a caller shading one receiver with many lights
// builds once; cone_only: see vsl_contribution.
VSL_INLINE vec3 light_contribution(CREF(Receiver) r, CREF(LobeSampler) lx, CREF(LightEval) e, uint stream,
                                   int method, float clamp_max, float multiplier, bool crease, bool cone_only) {
  // Bounce-0 records are exact samples of the direct light: never clamped
  // and never diffuse-only.
  bool direct = e.L.extra.z < 0.5f;
  if (method == METHOD_VPL) return vpl_contribution(r, e, false, 0.0f);
  if (method == METHOD_VPL_CLAMPED)
    return direct ? vpl_contribution(r, e, false, 0.0f) : vpl_contribution(r, e, true, clamp_max);
  vec3 axis;
  float sin2 = vsl_cone(r, e.L, axis);
  uint m = vsl_sample_count(lx.width, e, sin2, multiplier);
  return vsl_contribution(r, lx, e, m, stream, crease, cone_only);
}

VSL_INLINE vec3 light_contribution(Receiver r, LightEval e, uint stream, int method, float clamp_max,
                                   float multiplier, bool crease) {
  return light_contribution(r, receiver_lobe(r), e, stream, method, clamp_max, multiplier, crease, false);
}

VSL_INLINE vec3 light_contribution(Receiver r, VslLight L, uint stream, int method, float clamp_max,
                                   float multiplier, bool crease) {
  return light_contribution(r, light_eval(L), stream, method, clamp_max, multiplier, crease);
}

VSL_END

#endif
