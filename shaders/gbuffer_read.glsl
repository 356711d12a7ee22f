// Decoding the G-buffer into a Receiver (shared/light.h), for every pass
// that shades from it. Expects the GBUF_* images and the material table
// bound at the GBUF_* / SHADE_BIND_MATERIALS bindings of set 0.
#ifndef VSL_GBUFFER_READ_GLSL
#define VSL_GBUFFER_READ_GLSL

#include "shared/light.h"
#include "shared/types.h"

layout(binding = GBUF_POSITION, rgba32f) readonly uniform image2D g_position;
layout(binding = GBUF_NORMAL, rgba32f) readonly uniform image2D g_normal;
layout(binding = GBUF_BASE, rgba32f) readonly uniform image2D g_base;
layout(binding = GBUF_EMISSION, rgba32f) readonly uniform image2D g_emission;
layout(binding = GBUF_GEOMETRIC, rgba32f) readonly uniform image2D g_geometric;
layout(binding = GBUF_TANGENT, rgba32f) readonly uniform image2D g_tangent;
layout(std430, binding = SHADE_BIND_MATERIALS) readonly buffer Materials { GpuMaterial materials[]; };

// Specialization: scenes without anisotropy use an isotropic frame.
layout(constant_id = 0) const bool HAS_ANISOTROPY = true;

// False where no surface covers the pixel. ng: geometric normal facing the
// camera. camera: the eye position.
bool read_receiver(ivec2 p, vec3 camera, out Receiver r, out vec3 ng) {
  vec4 pos = imageLoad(g_position, p);
  r.x = pos.xyz;
  ng = vec3(0.0, 0.0, 1.0);
  if (pos.w < 0.5) return false;
  vec4 nr = imageLoad(g_normal, p);
  vec4 bm = imageLoad(g_base, p);
  vec4 ga = imageLoad(g_geometric, p);
  vec4 tr = imageLoad(g_tangent, p);
  // ior and specular come from the material table (the G-buffer keeps its id).
  GpuMaterial m = materials[uint(imageLoad(g_emission, p).w)];
  ng = ga.xyz;
  r.w_o = normalize(camera - pos.xyz);
  float anisotropy = HAS_ANISOTROPY ? m.params.z : 0.0;
  r.brdf = make_brdf_params(bm.rgb, bm.w, nr.w, anisotropy, m.extra.x, m.specular.w, m.specular.xyz);
  r.frame = make_frame(nr.xyz, tr.xyz, tr.w, HAS_ANISOTROPY ? m.params.w : 0.0);
  return true;
}

#endif
