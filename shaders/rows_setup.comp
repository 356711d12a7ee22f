#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/shadow.h"
#include "shared/types.h"

// MRCS rows, step 1: a cube shadow map centre at each sampled pixel's
// surface point, lifted off the surface along its geometric normal.
layout(local_size_x = CONFIG_ITEM_GROUP) in;

layout(binding = GBUF_POSITION, rgba32f) readonly uniform image2D g_position;
layout(binding = GBUF_GEOMETRIC, rgba32f) readonly uniform image2D g_geometric;
layout(std430, binding = ROWS_BIND_PIXELS) readonly buffer Pixels { uvec2 pixels[]; };
layout(std430, binding = ROWS_BIND_ROW_LIGHTS) writeonly buffer RowLights { GpuLight row_lights[]; };

layout(push_constant) uniform Push { RowPush pc; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.row_count) return;
  ivec2 px = ivec2(pixels[i]);
  vec4 pos = imageLoad(g_position, px);
  vec3 ng = imageLoad(g_geometric, px).xyz;
  GpuLight L;
  // Empty pixels keep a harmless map at the scene centre (their row is 0).
  vec3 c = pos.w > 0.5 ? pos.xyz + ng * (CONFIG_LIGHT_LIFT * pc.scene.w) : pc.scene.xyz;
  float far_z = 1.01 * (length(c - pc.scene.xyz) + pc.scene.w) + 1e-6;
  L.position = vec4(c, float(LIGHT_POINT));
  L.axis = vec4(0.0);
  L.intensity = vec4(pos.w > 0.5 ? 1.0 : 0.0, 0.0, 0.0, 0.0);
  L.shadow = vec4(float(6u * (i % pc.batch_rows)), SHADOW_NEAR_FRACTION * far_z, far_z, 0.0);
  row_lights[i] = L;
}
