// One light's contribution at a receiver for the chosen many-light method,
// without visibility: the same shared code the CPU runs (shared/vsl.h).
#ifndef VSL_MANY_LIGHT_GLSL
#define VSL_MANY_LIGHT_GLSL

#include "shared/random.h"
#include "shared/vsl.h"

layout(constant_id = 1) const int METHOD = METHOD_VSL;
// The VSL's crease normalisation (shared/vsl.h, vsl_light_area).
layout(constant_id = 2) const bool VSL_CREASE = false;

// stream: light_stream(point, light, seed) as host/gather.cpp forms it.
uint light_stream(uint point, uint light, uint seed) {
  return hash_combine(hash_combine(point, light), seed);
}

vec3 light_contribution(Receiver r, VslLight L, uint stream, float clamp_max, float multiplier) {
  // Bounce-0 records are exact samples of the direct light: never clamped
  // and never diffuse-only (host/gather.cpp does the same).
  bool direct = L.extra.z < 0.5;
  if (METHOD == METHOD_VPL) return vpl_contribution(r, L, false, 0.0);
  if (METHOD == METHOD_VPL_CLAMPED)
    return direct ? vpl_contribution(r, L, false, 0.0) : vpl_contribution(r, L, true, clamp_max);
  LightEval e = light_eval(L);
  vec3 axis;
  float sin2 = vsl_cone(r, L, axis);
  uint m = vsl_sample_count(r, e, sin2, multiplier);
  return vsl_contribution(r, e, m, stream, VSL_CREASE);
}

#endif
