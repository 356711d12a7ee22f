#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/types.h"
#include "gbuffer_read.glsl"
#include "shadow_lookup.glsl"

// Direct lighting from a batch of shadow-mapped lights, accumulated into the
// RGBA32F image. One invocation per pixel; the light loop stays inside the
// shader: on lavapipe a full-screen blended pass costs about 2 ms a draw.
layout(local_size_x = CONFIG_PIXEL_GROUP, local_size_y = CONFIG_PIXEL_GROUP) in;

layout(binding = SHADE_BIND_ACCUM, rgba32f) uniform image2D accum;
layout(std430, binding = SHADE_BIND_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(binding = SHADE_BIND_SHADOW) uniform sampler2DArrayShadow shadow_maps;

layout(push_constant) uniform Push { ShadePush pc; };

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy) + ivec2(pc.origin_x, pc.origin_y);
  if (p.x >= int(pc.width) || p.y >= int(pc.height)) return;
  vec3 sum = vec3(0.0);
  if (pc.add_emission != 0u) sum += imageLoad(g_emission, p).rgb;
  Receiver r;
  vec3 ng;
  if (read_receiver(p, pc.camera.xyz, r, ng)) {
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
        vec3 d = L.position.xyz - r.x;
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
          falloff *= max(dot(L.axis.xyz, -w_i), 0.0);  // the emitting side (render/lights.cpp)
        }
        radiance_in = L.intensity.rgb * falloff;
      }
      float cos_x = dot(r.frame.n, w_i);
      if (cos_x <= 0.0 || dot(ng, w_i) <= 0.0) continue;
      float vis = shadow_visibility(shadow_maps, L, r.x, ng, res, k_offset);
      if (vis <= 0.0) continue;
      sum += vis * radiance_in * cos_x * brdf_eval(r.brdf, r.frame, r.w_o, w_i);
    }
  }
  vec4 acc = imageLoad(accum, p);
  imageStore(accum, p, acc + vec4(sum * pc.camera.w, pc.add_emission != 0u ? pc.camera.w : 0.0));
}
