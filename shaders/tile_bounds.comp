#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/tile_cull.h"
#include "shared/types.h"

#include "gbuffer_read.glsl"

// Light culling, step 1: each TILE_SIZE^2 screen tile's receivers bounded
// (shared/tile_cull.h): a box of their positions, a cone of their
// geometric normals and their narrowest lobe, from the G-buffer of the
// --crop window.
layout(local_size_x = TILE_SIZE, local_size_y = TILE_SIZE) in;

layout(std430, binding = SHADE_BIND_TILE_BOUNDS) writeonly buffer Bounds { TileBounds bounds[]; };

layout(push_constant) uniform Push { ShadePush pc; };

shared vec4 s_pos[TILE_SIZE * TILE_SIZE];
shared vec4 s_ng[TILE_SIZE * TILE_SIZE];  // w: the receiver's lobe_solid_angle

void main() {
  uvec2 tile = gl_WorkGroupID.xy + uvec2(pc.origin_x, pc.origin_y) / uint(TILE_SIZE);
  ivec2 p = ivec2(tile * uint(TILE_SIZE) + gl_LocalInvocationID.xy);
  bool in_area = p.x >= int(pc.origin_x) && p.y >= int(pc.origin_y) && p.x < int(pc.origin_x + pc.area_w) &&
                 p.y < int(pc.origin_y + pc.area_h);
  // The cone-only bounds take the whole tile, also outside the --crop
  // window: the G-buffer is drawn over whole tiles (render/accumulate.cpp),
  // so that the order in which the columns add a pixel's lights is the
  // whole image's (culled pairs add zeros, which leave a sum as it was).
  bool in_image = p.x < int(pc.width) && p.y < int(pc.height);
  Receiver r;
  vec3 ng;
  // The same decoding as the columns', so the lobe is the one they size by.
  bool covered = in_image && read_receiver(p, pc.camera.xyz, r, ng);
  uint me = gl_LocalInvocationIndex;
  // w: 0 none, 1 outside the window, 2 in it.
  s_pos[me] = covered ? vec4(r.x, in_area ? 2.0 : 1.0) : vec4(0.0);
  s_ng[me] = covered ? vec4(ng, lobe_solid_angle(r.brdf)) : vec4(0.0);
  barrier();
  if (me != 0u) return;
  // One invocation per tile reduces: 64 pixels, a few hundred flops.
  TileBounds b = tile_bounds_begin();
  for (uint i = 0u; i < uint(TILE_SIZE * TILE_SIZE); ++i)
    if (s_pos[i].w != 0.0) {
      tile_bounds_add_any(b, s_pos[i].xyz, s_ng[i].w);
      if (s_pos[i].w == 2.0) tile_bounds_add(b, s_pos[i].xyz, s_ng[i].xyz);
    }
  tile_bounds_axis(b);
  for (uint i = 0u; i < uint(TILE_SIZE * TILE_SIZE); ++i)
    if (s_pos[i].w == 2.0) tile_bounds_widen(b, s_ng[i].xyz);
  tile_bounds_finish(b);
  bounds[tile.y * pc.tiles_x + tile.x] = b;
}
