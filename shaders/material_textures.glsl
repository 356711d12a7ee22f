// A material's texture slots as the G-buffer samples them: the same
// lookups as the CPU's (scene/surface_material.cpp): sRGB colour roles and
// linear data roles (the image formats decode), bilinear, the texture's
// wrap modes, KHR_texture_transform, TEXCOORD_0 or 1.
#ifndef VSL_MATERIAL_TEXTURES_GLSL
#define VSL_MATERIAL_TEXTURES_GLSL

#include "shared/types.h"

bool tex_present(GpuTextureRef r) { return r.v.w > 0.5; }

vec2 tex_uv(GpuTextureRef r, vec2 uv0, vec2 uv1) {
  vec3 uv = vec3(r.u.w > 0.5 ? uv1 : uv0, 1.0);
  return vec2(dot(r.u.xyz, uv), dot(r.v.xyz, uv));
}

// The normal-mapped normal (glTF, MikkTSpace conventions), as
// scene/surface_material.cpp's perturb_normal.
vec3 perturb_normal(vec3 n, vec4 tangent, vec3 texel_rgb, float scale) {
  vec3 t = tangent.xyz - n * dot(n, tangent.xyz);
  float tl = dot(t, t);
  if (!(tl > 1e-20)) return n;
  t *= inversesqrt(tl);
  vec3 b = cross(n, t) * (tangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = texel_rgb * 2.0 - 1.0;
  vec3 p = t * (m.x * scale) + b * (m.y * scale) + n * m.z;
  float pl = dot(p, p);
  if (!(pl > 1e-20)) return n;
  return p * inversesqrt(pl);
}

#endif
