#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"
#include "shared/brdf.h"
#include "shared/shadow.h"

// Direct lighting from a batch of shadow-mapped lights, accumulated into the
// RGBA32F image. One invocation per pixel; the light loop stays inside the
// shader (LIMITS.md: cheaper than one blended pass per light).
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = GBUF_POSITION, rgba32f) readonly uniform image2D g_position;
layout(binding = GBUF_NORMAL, rgba32f) readonly uniform image2D g_normal;
layout(binding = GBUF_BASE, rgba32f) readonly uniform image2D g_base;
layout(binding = GBUF_EMISSION, rgba32f) readonly uniform image2D g_emission;
layout(binding = GBUF_GEOMETRIC, rgba32f) readonly uniform image2D g_geometric;
layout(binding = GBUF_TANGENT, rgba32f) readonly uniform image2D g_tangent;
layout(binding = SHADE_BIND_ACCUM, rgba32f) uniform image2D accum;
layout(std430, binding = SHADE_BIND_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(binding = SHADE_BIND_SHADOW) uniform sampler2DArrayShadow shadow_maps;
layout(std430, binding = SHADE_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };

layout(push_constant) uniform Push { ShadePush pc; };

// Specialization: scenes without anisotropy use an isotropic frame.
layout(constant_id = 0) const bool HAS_ANISOTROPY = true;

// 2x2 bilinear-weighted compare filter with textureGather (lavapipe has no
// linear filtering of D32, so hardware PCF is unavailable).
float shadow_test(ShadowCoord sc, float res) {
  vec2 t = sc.uv * res - 0.5;
  vec2 f = fract(t);
  vec2 centre = (floor(t) + 1.0) / res;
  vec4 g = textureGather(shadow_maps, vec3(centre, sc.layer), sc.depth);
  // Gather order: (0,1), (1,1), (1,0), (0,0).
  return mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
}

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= int(pc.width) || p.y >= int(pc.height)) return;
  vec4 pos = imageLoad(g_position, p);
  vec3 sum = vec3(0.0);
  if (pc.add_emission != 0u) sum += imageLoad(g_emission, p).rgb;
  if (pos.w > 0.5) {
    vec4 nr = imageLoad(g_normal, p);
    vec4 bm = imageLoad(g_base, p);
    vec4 ga = imageLoad(g_geometric, p);
    vec4 tr = imageLoad(g_tangent, p);
    // ior and specular come from the material table (the G-buffer keeps its id).
    GpuMaterial m = materials[uint(imageLoad(g_emission, p).w)];
    vec3 x = pos.xyz;
    vec3 n = nr.xyz;
    vec3 ng = ga.xyz;
    vec3 w_o = normalize(pc.camera.xyz - x);
    float anisotropy = HAS_ANISOTROPY ? ga.w : 0.0;
    BrdfParams bp = make_brdf_params(bm.rgb, bm.w, nr.w, anisotropy, m.extra.x, m.specular.w,
                                     m.specular.xyz);
    Frame fr = make_frame(n, tr.xyz, 1.0, HAS_ANISOTROPY ? tr.w : 0.0);
    float res = float(pc.shadow_resolution);
    uint first = pc.first_light;
    uint count = pc.light_count;
    float k_offset = pc.normal_offset;
    for (uint i = 0u; i < count; ++i) {
      GpuLight L = lights[first + i];
      int kind = int(L.position.w);
      vec3 w_i;
      vec3 radiance_in;  // irradiance-like term before the BRDF and cos
      if (kind == LIGHT_DIRECTIONAL) {
        w_i = -L.axis.xyz;
        radiance_in = L.intensity.rgb;
      } else {
        vec3 d = L.position.xyz - x;
        float d2 = max(dot(d, d), 1e-30);
        w_i = d * inversesqrt(d2);
        float falloff = 1.0 / d2;
        if (kind == LIGHT_SPOT) {
          float cd = dot(L.axis.xyz, -w_i);
          float cos_outer = L.axis.w;
          float cos_inner = L.intensity.w;
          float t = clamp((cd - cos_outer) / max(cos_inner - cos_outer, 1e-4), 0.0, 1.0);
          falloff *= t * t;
        } else if (kind == LIGHT_AREA_SAMPLE) {
          float c = dot(L.axis.xyz, -w_i);
          falloff *= L.shadow.w > 0.5 ? abs(c) : max(c, 0.0);
        }
        radiance_in = L.intensity.rgb * falloff;
      }
      float cos_x = dot(n, w_i);
      if (cos_x <= 0.0 || dot(ng, w_i) <= 0.0) continue;
      // Normal offset scaled by the texel footprint, pushed along the
      // geometric normal: removes acne without moving contact shadows far.
      ShadowCoord sc0 = shadow_coord(L, x, res);
      vec3 x_off = x + ng * (k_offset * sc0.texel_world);
      ShadowCoord sc = shadow_coord(L, x_off, res);
      float vis = shadow_test(sc, res);
      if (vis <= 0.0) continue;
      sum += vis * radiance_in * cos_x * brdf_eval(bp, fr, w_o, w_i);
    }
  }
  vec4 acc = imageLoad(accum, p);
  imageStore(accum, p, acc + vec4(sum * pc.camera.w, pc.add_emission != 0u ? pc.camera.w : 0.0));
}
