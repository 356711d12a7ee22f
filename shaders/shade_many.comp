#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/types.h"
#include "columns.glsl"

// Column shading as a compute pass: one invocation per pixel, adding into
// the RGBA32F accumulation image (the full-screen fragment pass,
// shade_many.frag, is the other form; docs/bench.md compares them).
layout(local_size_x = CONFIG_PIXEL_GROUP, local_size_y = CONFIG_PIXEL_GROUP) in;

layout(binding = SHADE_BIND_ACCUM, rgba32f) uniform image2D accum;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy) + ivec2(pc.origin_x, pc.origin_y);
  if (p.x >= int(pc.width) || p.y >= int(pc.height)) return;
  vec4 add = shade_columns(p);
  imageStore(accum, p, imageLoad(accum, p) + add);
}
