// Shadow-map visibility of a point from a shadow-mapped light (GpuLight):
// normal offset by the texel footprint, then a 2x2 bilinear-weighted compare
// filter with textureGather (lavapipe has no linear filtering of D32, so
// hardware PCF is unavailable).
#ifndef VSL_SHADOW_LOOKUP_GLSL
#define VSL_SHADOW_LOOKUP_GLSL

#include "shared/shadow.h"

float shadow_filter(sampler2DArrayShadow maps, ShadowCoord sc, float res) {
  vec2 t = sc.uv * res - 0.5;
  vec2 f = fract(t);
  vec2 centre = (floor(t) + 1.0) / res;
  vec4 g = textureGather(maps, vec3(centre, sc.layer), sc.depth);
  // Gather order: (0,1), (1,1), (1,0), (0,0).
  return mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
}

// x: the point; n_off: the direction to offset it in (its geometric normal
// on its own front side, which the caller has checked faces the light);
// k_offset: the normal offset in texels. Behind a hemicube: shadowed.
float shadow_visibility(sampler2DArrayShadow maps, GpuLight L, vec3 x, vec3 n_off, float res, float k_offset) {
  ShadowCoord sc0 = shadow_coord(L, x, res);
  if (sc0.layer < 0.0) return 0.0;
  vec3 x_off = x + n_off * (k_offset * sc0.texel_world);
  ShadowCoord sc = shadow_coord(L, x_off, res);
  return sc.layer < 0.0 ? 0.0 : shadow_filter(maps, sc, res);
}

#endif
