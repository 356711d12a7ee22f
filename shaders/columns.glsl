// Column shading of one pixel (shade_many.comp and shade_many.frag): a
// batch of virtual lights (VSL or VPL) with their shadow maps, each
// weighted (MRCS representative weight, 1 for brute force). Returns what
// the pixel's accumulation gains: rgb, and its sample weight in alpha.
#ifndef VSL_COLUMNS_GLSL
#define VSL_COLUMNS_GLSL

#include "gbuffer_read.glsl"
#include "many_light.glsl"
#include "shadow_lookup.glsl"
#include "shared/light_shadow.h"

// The batch's lights as uniform buffers, each a window of COLUMN_WINDOW
// records at the batch's dynamic offset (render/columns.cpp): lavapipe reads
// a storage buffer lane by lane, a uniform buffer with one gather per value,
// which took the default 512x512 render's columns from 6.6 to 5.8 s.
layout(constant_id = 3) const uint COLUMN_WINDOW = 128;
layout(std140, binding = SHADE_BIND_LIGHTS) uniform Lights { VslLight lights[COLUMN_WINDOW]; };
layout(std140, binding = SHADE_BIND_SHADOW_INFO) uniform Shadows { GpuLight shadows[COLUMN_WINDOW]; };
layout(binding = SHADE_BIND_SHADOW) uniform sampler2DArrayShadow shadow_maps;
// Per tile, the batch's lights it may receive (tile_cull.comp).
layout(std430, binding = SHADE_BIND_TILE_MASKS) readonly buffer TileMasks { uint tile_masks[]; };
layout(std140, binding = SHADE_BIND_LIGHT_EVALS) uniform Evals { PackedLightEval evals[COLUMN_WINDOW]; };

layout(push_constant) uniform Push { ShadePush pc; };

// The settings one pixel's loop reads: push constants read in a loop are
// reloaded each time on lavapipe.
struct ColumnLoop {
  float res;
  uint first;
  float k_offset;
  uint seed;
  float clamp_max;
  float multiplier;
  vec4 light_frame;
  uint pixel;
};

// Light i of the batch at the pixel: visibility times its contribution.
// cone_only: the tile's receivers all take the VSL's cone-only path for it
// (tile_cull.comp), so the call leaves out the BRDF strategies' code.
vec3 shade_column(ColumnLoop c, Receiver r, vec3 ng, LobeSampler lx, uint i, bool cone_only) {
  VslLight L = lights[c.first + i];
  // Only the layer, range and weight are loaded: the rest follows from L.
  GpuLight S;
  S.shadow = shadows[c.first + i].shadow;
  S.intensity = shadows[c.first + i].intensity;
  light_shadow_placement(L, c.light_frame, S);
  // Visibility from the light's centre (docs/method.md section 2), first:
  // one filtered lookup is far cheaper than the integral it can skip.
  // A light behind the receiver's own surface is shadowed by it: the
  // point is never offset through its surface (a leak through thin walls).
  vec3 to_light = light_kind(L) == VL_DIRECTIONAL ? -L.n_kind.xyz : L.p_radius.xyz - r.x;
  if (dot(ng, to_light) <= 0.0) return vec3(0.0);
  float vis = shadow_visibility(shadow_maps, S, r.x, ng, c.res, c.k_offset);
  if (vis <= 0.0) return vec3(0.0);
  uint stream = light_stream(c.pixel, uint(S.intensity.y), c.seed);
  vec3 v = light_contribution(r, lx, unpack_light_eval(L, evals[c.first + i]), stream, c.clamp_max, c.multiplier,
                              cone_only);
  return (vis * S.intensity.x) * v;
}

vec4 shade_columns(ivec2 p) {
  vec3 sum = vec3(0.0);
  if (pc.add_emission != 0u) sum += imageLoad(g_emission, p).rgb;
  Receiver r;
  vec3 ng;
  if (read_receiver(p, pc.camera.xyz, r, ng)) {
    ColumnLoop c;
    c.res = float(pc.shadow_resolution);
    c.first = pc.first_light;
    c.k_offset = pc.normal_offset;
    c.seed = pc.seed;
    c.clamp_max = pc.clamp_max;
    c.multiplier = pc.vsl_multiplier;
    c.light_frame = pc.light_frame;
    c.pixel = uint(p.y) * pc.width + uint(p.x);
    uint count = pc.light_count;
    // The receiver's lobe, once per pixel (llvmpipe hoists nothing out of a loop).
    LobeSampler lx = receiver_lobe(r);
    const uint words = (COLUMN_WINDOW + 31u) / 32u;
    uint tile = (uint(p.y) / uint(TILE_SIZE) * pc.tiles_x + uint(p.x) / uint(TILE_SIZE)) * 2u * words;
    // The set bits of the tile's masks, lowest first: the trip count is the
    // tile's, the same for all its pixels. Each loop's cost is its trip
    // count times its code, so the cone-only lights go through the lean one.
    // Each loop tests its exit at its bottom too, as vsl_contribution's does
    // (shared/vsl.h): otherwise llvmpipe runs its body once more, masked.
    uint w = 0u;
    for (;;) {
      if (w * 32u >= count) break;
      uint cone = tile_masks[tile + words + w];
      uint m = cone;
      for (;;) {
        if (m == 0u) break;
        uint i = w * 32u + uint(findLSB(m));
        m &= m - 1u;
        sum += shade_column(c, r, ng, lx, i, true);
        if (m == 0u) break;
      }
      m = tile_masks[tile + w] & ~cone;
      for (;;) {
        if (m == 0u) break;
        uint i = w * 32u + uint(findLSB(m));
        m &= m - 1u;
        sum += shade_column(c, r, ng, lx, i, false);
        if (m == 0u) break;
      }
      if (++w * 32u >= count) break;
    }
  }
  return vec4(sum * pc.camera.w, pc.add_emission != 0u ? pc.camera.w : 0.0);
}

#endif
