#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"
#include "material_textures.glsl"

layout(location = 0) in vec3 v_position;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec2 v_uv;
layout(location = 3) in vec4 v_tangent;
layout(location = 4) in vec2 v_uv1;
layout(location = 5) in vec4 v_color;

layout(push_constant) uniform Push { GbufferPush pc; };

layout(std430, set = GBUF_SET_SCENE, binding = GBUF_BIND_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(set = GBUF_SET_MATERIAL, binding = GBUF_BIND_BASE_TEXTURE) uniform sampler2D base_texture;
layout(set = GBUF_SET_MATERIAL, binding = GBUF_BIND_MR_TEXTURE) uniform sampler2D mr_texture;
layout(set = GBUF_SET_MATERIAL, binding = GBUF_BIND_NORMAL_TEXTURE) uniform sampler2D normal_texture;
layout(set = GBUF_SET_MATERIAL, binding = GBUF_BIND_EMISSIVE_TEXTURE) uniform sampler2D emissive_texture;

// Specialization: scenes without textures skip the lookups entirely.
layout(constant_id = 0) const bool HAS_TEXTURES = true;

layout(location = GBUF_POSITION) out vec4 o_position;
layout(location = GBUF_NORMAL) out vec4 o_normal;
layout(location = GBUF_BASE) out vec4 o_base;
layout(location = GBUF_EMISSION) out vec4 o_emission;
layout(location = GBUF_GEOMETRIC) out vec4 o_geometric;
layout(location = GBUF_TANGENT) out vec4 o_tangent;

void main() {
  GpuMaterial m = materials[pc.material];
  bool double_sided = m.emission.w > 0.5;
  // Every surface reflects on both faces, as in the ray paths (README,
  // conventions); doubleSided only lets an emitter's back face emit.

  // The material at this point: scene/surface_material.cpp's
  // evaluate_material, texel for texel.
  vec4 base = m.base_color * v_color;
  float metallic = m.params.x;
  float roughness = m.params.y;
  vec3 emission = m.emission.rgb;
  if (HAS_TEXTURES) {
    if (tex_present(m.base_tex)) base *= texture(base_texture, tex_uv(m.base_tex, v_uv, v_uv1));
    if (tex_present(m.mr_tex)) {
      vec4 mr = texture(mr_texture, tex_uv(m.mr_tex, v_uv, v_uv1));
      metallic *= mr.b;
      roughness *= mr.g;
    }
    if (tex_present(m.emissive_tex)) emission *= texture(emissive_texture, tex_uv(m.emissive_tex, v_uv, v_uv1)).rgb;
  }
  // Cut-outs (MASK, and BLEND as MASK at 0.5): a hole is no surface.
  if (m.extra.y >= 0.0 && base.a < m.extra.y) discard;

  vec3 ng = normalize(cross(dFdx(v_position), dFdy(v_position)));
  // Orient the geometric normal to the side the camera sees.
  ng = gl_FrontFacing ? ng : -ng;
  vec3 ns = v_normal;
  float len = length(ns);
  ns = len > 1e-20 ? ns / len : ng;
  if (!gl_FrontFacing) ns = -ns;
  // The cross-product normal has the raster's orientation: make it agree
  // with the shading normal's side.
  if (dot(ng, ns) < 0.0) ng = -ng;
  if (HAS_TEXTURES && tex_present(m.normal_tex))
    ns = perturb_normal(ns, v_tangent, texture(normal_texture, tex_uv(m.normal_tex, v_uv, v_uv1)).rgb, m.extra.z);

  o_position = vec4(v_position, 1.0);
  o_normal = vec4(ns, roughness);
  o_base = vec4(base.rgb, metallic);
  o_emission = vec4((gl_FrontFacing || double_sided) ? emission : vec3(0.0), float(pc.material));
  // The material's anisotropy comes from the material table (read_receiver);
  // w keeps the vertex's bitangent sign, as the ray paths do.
  o_geometric = vec4(ng, 0.0);
  o_tangent = vec4(v_tangent.xyz, v_tangent.w < 0.0 ? -1.0 : 1.0);
}
