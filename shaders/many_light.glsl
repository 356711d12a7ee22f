// The many-light contribution with the pipeline's method and crease
// switches as specialization constants (shared/contribution.h).
#ifndef VSL_MANY_LIGHT_GLSL
#define VSL_MANY_LIGHT_GLSL

#include "shared/contribution.h"

layout(constant_id = 1) const int METHOD = METHOD_VSL;
// The VSL's crease normalisation (shared/vsl.h, vsl_light_area).
layout(constant_id = 2) const bool VSL_CREASE = false;

vec3 light_contribution(Receiver r, VslLight L, uint stream, float clamp_max, float multiplier) {
  return light_contribution(r, L, stream, METHOD, clamp_max, multiplier, VSL_CREASE);
}

vec3 light_contribution(Receiver r, LobeSampler lx, LightEval e, uint stream, float clamp_max,
                        float multiplier, bool cone_only) {
  return light_contribution(r, lx, e, stream, METHOD, clamp_max, multiplier, VSL_CREASE, cone_only);
}

#endif
