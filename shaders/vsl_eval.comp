#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/eval.h"

// Evaluates a list of (receiver, light) cases with the shared VSL/VPL code:
// the GPU half of the CPU-against-GPU check.
layout(local_size_x = CONFIG_ITEM_GROUP) in;
layout(std430, binding = 0) readonly buffer Cases { EvalCase cases[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
layout(push_constant) uniform Push { uint count; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  results[i] = vec4(evaluate_case(cases[i]), 0.0);
}
