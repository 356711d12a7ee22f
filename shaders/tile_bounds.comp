#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/tile_cull.h"
#include "shared/types.h"

// Light culling, step 1: each TILE_SIZE^2 screen tile's receivers bounded
// (shared/tile_cull.h): a box of their positions and a cone of their
// geometric normals, from the G-buffer of the --crop window.
layout(local_size_x = TILE_SIZE, local_size_y = TILE_SIZE) in;

layout(binding = GBUF_POSITION, rgba32f) readonly uniform image2D g_position;
layout(binding = GBUF_GEOMETRIC, rgba32f) readonly uniform image2D g_geometric;
layout(std430, binding = SHADE_BIND_TILE_BOUNDS) writeonly buffer Bounds { TileBounds bounds[]; };

layout(push_constant) uniform Push { ShadePush pc; };

shared vec4 s_pos[TILE_SIZE * TILE_SIZE];
shared vec3 s_ng[TILE_SIZE * TILE_SIZE];

void main() {
  uvec2 tile = gl_WorkGroupID.xy + uvec2(pc.origin_x, pc.origin_y) / uint(TILE_SIZE);
  ivec2 p = ivec2(tile * uint(TILE_SIZE) + gl_LocalInvocationID.xy);
  bool in_area = p.x >= int(pc.origin_x) && p.y >= int(pc.origin_y) && p.x < int(pc.origin_x + pc.area_w) &&
                 p.y < int(pc.origin_y + pc.area_h);
  vec4 pos = in_area ? imageLoad(g_position, p) : vec4(0.0);
  vec3 ng = in_area ? imageLoad(g_geometric, p).xyz : vec3(0.0);
  uint me = gl_LocalInvocationIndex;
  s_pos[me] = vec4(pos.xyz, pos.w >= 0.5 ? 1.0 : 0.0);
  s_ng[me] = ng;
  barrier();
  if (me != 0u) return;
  // One invocation per tile reduces: 64 pixels, a few hundred flops.
  TileBounds b = tile_bounds_begin();
  for (uint i = 0u; i < uint(TILE_SIZE * TILE_SIZE); ++i)
    if (s_pos[i].w != 0.0) tile_bounds_add(b, s_pos[i].xyz, s_ng[i]);
  tile_bounds_axis(b);
  for (uint i = 0u; i < uint(TILE_SIZE * TILE_SIZE); ++i)
    if (s_pos[i].w != 0.0) tile_bounds_widen(b, s_ng[i]);
  tile_bounds_finish(b);
  bounds[tile.y * pc.tiles_x + tile.x] = b;
}
