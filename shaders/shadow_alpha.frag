#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"
#include "material_textures.glsl"

// Cut-outs in the shadow maps: a hole (base alpha under the cutoff, as the
// G-buffer and the rays test it) casts no shadow.
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec2 v_uv1;
layout(location = 2) in float v_alpha;

layout(push_constant) uniform Push { ShadowPush pc; };
layout(std430, binding = SHADOW_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };
layout(set = GBUF_SET_MATERIAL, binding = GBUF_BIND_BASE_TEXTURE) uniform sampler2D base_texture;

void main() {
  GpuMaterial m = materials[pc.material];
  float alpha = m.base_color.a * v_alpha;
  if (tex_present(m.base_tex)) alpha *= texture(base_texture, tex_uv(m.base_tex, v_uv, v_uv1)).a;
  if (alpha < m.extra.y) discard;
}
