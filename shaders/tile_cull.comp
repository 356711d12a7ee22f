#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/tile_cull.h"
#include "shared/types.h"

// Light culling, step 2: per tile of the --crop window, a bit for each of
// the batch's lights that the tile's receivers may take light from, and a
// second word of those of them that every receiver shades by the VSL's
// cone-only path (shared/tile_cull.h); columns.glsl loops over the set bits
// only, the second word's by the cone-only code. light_cull = 0: every bit
// of the first word set, none of the second (culling off, for comparison).
layout(local_size_x = CONFIG_ITEM_GROUP) in;

layout(constant_id = 1) const int METHOD = METHOD_VSL;
layout(constant_id = 3) const uint COLUMN_WINDOW = 128;
layout(std140, binding = SHADE_BIND_LIGHTS) uniform Lights { VslLight lights[COLUMN_WINDOW]; };
layout(std430, binding = SHADE_BIND_TILE_BOUNDS) readonly buffer Bounds { TileBounds bounds[]; };
layout(std430, binding = SHADE_BIND_TILE_MASKS) writeonly buffer Masks { uint masks[]; };
layout(std430, binding = SHADE_BIND_TILE_COUNTS) buffer Counts { uint counts[]; };

layout(push_constant) uniform Push { ShadePush pc; };

void main() {
  uvec2 t0 = uvec2(pc.origin_x, pc.origin_y) / uint(TILE_SIZE);
  uvec2 t1 = (uvec2(pc.origin_x + pc.area_w, pc.origin_y + pc.area_h) + uvec2(TILE_SIZE - 1)) / uint(TILE_SIZE);
  uint span = t1.x - t0.x;
  uint i = gl_GlobalInvocationID.x;
  if (i >= span * (t1.y - t0.y)) return;
  uvec2 tile = t0 + uvec2(i % span, i / span);
  uint index = tile.y * pc.tiles_x + tile.x;
  TileBounds b = bounds[index];
  bool vsl = METHOD != METHOD_VPL && METHOD != METHOD_VPL_CLAMPED;
  const uint words = (COLUMN_WINDOW + 31u) / 32u;
  uint kept = 0u;
  uint cone = 0u;
  for (uint w = 0u; w < words; ++w) {
    uint m = 0u;
    uint c = 0u;
    for (uint k = 0u; k < 32u; ++k) {
      uint li = w * 32u + k;
      if (li >= pc.light_count) break;
      VslLight L = lights[pc.first_light + li];
      float margin = vsl && L.p_radius.w > 0.0 ? float(VSL_FACING_MARGIN) : 0.0;
      if (pc.light_cull == 0u || tile_may_receive(b, L, margin)) {
        m |= 1u << k;
        if (vsl && pc.light_cull != 0u && tile_cone_only(b, L, lobe_solid_angle(light_brdf(L)))) c |= 1u << k;
      }
    }
    masks[index * 2u * words + w] = m;
    masks[index * 2u * words + words + w] = c;
    kept += uint(bitCount(m));
    cone += uint(bitCount(c));
  }
  // One invocation per tile and dispatch: no atomics needed.
  if (b.lo.w > 0.0) {
    counts[3u * index] += kept;
    counts[3u * index + 1u] += pc.light_count;
    counts[3u * index + 2u] += cone;
  }
}
