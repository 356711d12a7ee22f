// One evaluation of a light contribution at a receiver, as the GPU check
// pass (shaders/vsl_eval.comp) and the CPU run it. The receiver travels in a
// VslLight: p = x, n = shading normal, w_in = w_o, and the BRDF fields.
#ifndef VSL_SHARED_EVAL_H
#define VSL_SHARED_EVAL_H

#include "shared/vsl.h"

VSL_BEGIN

#define EVAL_VSL 0u
#define EVAL_VPL 1u
#define EVAL_VPL_DIFFUSE 2u

struct EvalCase {
  VslLight receiver;
  VslLight light;
  uvec4 params;  // x: samples (0 = vsl_sample_count with multiplier 1), y: stream, z: EVAL_*, w: unused
  vec4 clamp_max;  // x: VPL clamp (<= 0: none)
};

VSL_INLINE Receiver receiver_from(VslLight R) {
  Receiver r;
  r.x = vec3(R.p_radius);
  r.w_o = vec3(R.w_in);
  r.brdf = light_brdf(R);
  r.frame = light_frame(R);
  return r;
}

VSL_INLINE vec3 evaluate_case(EvalCase c) {
  Receiver r = receiver_from(c.receiver);
  if (c.params.z == EVAL_VPL) return vpl_contribution(r, c.light, false, c.clamp_max.x);
  if (c.params.z == EVAL_VPL_DIFFUSE) return vpl_contribution(r, c.light, true, c.clamp_max.x);
  uint samples = c.params.x;
  if (samples == 0u) {
    vec3 axis;
    samples = vsl_sample_count(r, c.light, vsl_cone(r, c.light, axis), 1.0f);
  }
  return vsl_contribution(r, c.light, samples, c.params.y);
}

VSL_END

#endif
