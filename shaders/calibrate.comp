#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
// The calibration kernel of `vsl bench`: per sample, 36 vec4 FMAs (288 FLOP,
// about the VSL estimator's arithmetic per sample) and one 2x2 compare
// gather from a D32 array, like the shading loop's shadow lookup. Its time
// per (invocation, sample) is the machine's own unit for shading figures.
layout(local_size_x = CONFIG_ITEM_GROUP) in;

layout(binding = 0) uniform sampler2DArrayShadow maps;
layout(std430, binding = 1) writeonly buffer Out { float result[]; };
layout(push_constant) uniform Push {
  uint samples;
  uint layers;
  uint side;  // the map's width in texels
  uint pad;
} pc;

void main() {
  uint id = gl_GlobalInvocationID.x;
  uint samples = pc.samples;  // push constants read in a loop are reloaded on lavapipe
  uint layers = pc.layers;
  float side = float(pc.side);
  vec4 a0 = vec4(float(id & 255u) * 1e-3);
  vec4 a1 = a0 + 0.1, a2 = a0 + 0.2, a3 = a0 + 0.3;
  const vec4 b = vec4(0.999, 0.998, 0.997, 0.996);
  vec4 c = vec4(1e-4);
  // Neighbouring invocations read neighbouring texels (coherent, as pixels do).
  vec2 uv = (vec2(float(id % pc.side), float((id / pc.side) % pc.side)) + 0.5) / side;
  float vis = 0.0;
  for (uint s = 0u; s < samples; ++s) {
    for (int k = 0; k < 9; ++k) {
      a0 = fma(a0, b, c);
      a1 = fma(a1, b, c);
      a2 = fma(a2, b, c);
      a3 = fma(a3, b, c);
    }
    vec4 g = textureGather(maps, vec3(uv, float(s % layers)), 0.5 + a0.x * 1e-6);
    vis += g.x + g.w;
    c += vec4(vis * 1e-9);  // the next sample depends on this lookup
  }
  result[id] = a0.x + a1.y + a2.z + a3.w + vis;
}
