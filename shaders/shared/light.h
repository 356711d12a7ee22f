// The virtual light as both sides see it, its emission lobe, and the
// receiving point: what the VPL and VSL contributions (vpl.h, vsl.h) share.
#ifndef VSL_SHARED_LIGHT_H
#define VSL_SHARED_LIGHT_H

#include "shared/brdf.h"
#include "shared/cone.h"
#include "shared/lang.h"

VSL_BEGIN

#define VL_SURFACE 0      // reflects Phi by its BRDF (bounce >= 1)
#define VL_AREA 1         // a point on an area emitter: cosine emission about n
#define VL_POINT 2        // isotropic
#define VL_SPOT 3         // glTF cone falloff about n
#define VL_DIRECTIONAL 4  // parallel light travelling along n

// 128 bytes, std430-compatible (vec4s only); see host/pack_light.cpp.
struct VslLight {
  vec4 p_radius;     // xyz position, w VSL radius
  vec4 n_kind;       // xyz normal / axis / direction, w kind (VL_*)
  vec4 w_in;         // xyz direction the light arrived from (Surface), w metallic
  vec4 phi;          // rgb power (W), w roughness
  vec4 base;         // rgb base colour, w anisotropy strength (Spot: x cos inner, y cos outer)
  vec4 tangent;      // xyz anisotropy tangent, w anisotropy rotation
  vec4 specular;     // rgb specular colour, w specular factor
  vec4 extra;        // x ior, y bitangent sign, z bounce, w directional disk radius
};

// The receiving point: position, view direction and its BRDF.
struct Receiver {
  vec3 x;
  vec3 w_o;
  BrdfParams brdf;
  Frame frame;
};

VSL_INLINE int light_kind(VslLight L) { return int(L.n_kind.w + 0.5f); }

VSL_INLINE BrdfParams light_brdf(VslLight L) {
  return make_brdf_params(vec3(L.base), L.w_in.w, L.phi.w, L.base.w, L.extra.x, L.specular.w,
                          vec3(L.specular));
}

VSL_INLINE Frame light_frame(VslLight L) {
  return make_frame(vec3(L.n_kind), vec3(L.tangent), L.extra.y, L.tangent.w);
}

// glTF spot attenuation t^2, and its normalisation so the lobe is a density
// of power over directions: integral of t^2 over the sphere.
VSL_INLINE float spot_attenuation(vec3 axis, float cos_inner, float cos_outer, vec3 w) {
  float c = dot(axis, w);
  float t = clamp((c - cos_outer) / max(cos_inner - cos_outer, 1e-6f), 0.0f, 1.0f);
  return t * t;
}

VSL_INLINE float spot_integral(float cos_inner, float cos_outer) {
  return 2.0f * float(VSL_PI) * ((1.0f - cos_inner) + max(cos_inner - cos_outer, 0.0f) / 3.0f);
}

// A light unpacked once for many evaluations: its BRDF and frame are built
// here, not per sample (they cost a cos, a sin and a normalisation).
// An area emitter's point is a surface light whose BRDF is a white Lambert
// seen from its normal (f cos = cos / pi, the VL_AREA lobe), so the VSL
// estimator evaluates and samples both kinds by the same code.
struct LightEval {
  VslLight L;
  int kind;
  vec3 n;
  BrdfParams brdf;
  Frame frame;
  vec3 w_in;        // the BRDF's view direction: L.w_in, or n for VL_AREA
  float spec_prob;  // specular_probability(brdf, n . w_in), for sampling and pdfs
};

// Whether the light's lobe is a BRDF (VL_SURFACE, and VL_AREA as a Lambert).
VSL_INLINE bool light_has_brdf(int kind) { return kind == VL_SURFACE || kind == VL_AREA; }

VSL_INLINE LightEval light_eval(VslLight L) {
  LightEval e;
  e.L = L;
  e.kind = light_kind(L);
  e.n = vec3(L.n_kind);
  e.w_in = e.n;
  // Every frame has n = L.n_kind and b = cross(n, t), so that a packed light
  // need not carry them (PackedLightEval). Sources without a BRDF never
  // sample or weight by their frame; theirs is any t.
  vec3 unused;
  if (e.kind == VL_SURFACE) {
    e.brdf = light_brdf(L);
    e.frame = light_frame(L);
    e.w_in = vec3(L.w_in);
  } else if (e.kind == VL_AREA) {
    e.brdf = make_brdf_params(vec3(1.0f), 0.0f, 1.0f, 0.0f, 1.5f, 0.0f, vec3(0.0f));
    orthonormal_basis(e.n, e.frame.t, unused);
  } else {
    e.brdf = make_brdf_params(vec3(0.0f), 0.0f, 1.0f, 0.0f, 1.5f, 0.0f, vec3(0.0f));
    e.frame.t = vec3(1.0f, 0.0f, 0.0f);
  }
  e.frame.n = e.n;
  e.frame.b = cross(e.frame.n, e.frame.t);
  e.spec_prob = specular_probability(e.brdf, dot(e.frame.n, e.w_in));
  return e;
}

// A LightEval as a buffer holds it (64 bytes, std430: vec4s only), made once
// per light on the host, so the columns' per-pixel loop does not rebuild the
// BRDF and frame (a cos, a sin and a normalisation) for every pixel. The
// kind, n and b come from the light itself: lavapipe loads a light's
// records value by value for each pixel, and leaving these 7 values (and 7
// of the shadow entry) out took 4.5 % off the columns (docs/bench.md).
struct PackedLightEval {
  vec4 base_metallic;   // brdf.base_color, brdf.metallic
  vec4 alphas_f90;      // brdf.alpha_t, brdf.alpha_b, brdf.dielectric_f90, unused
  vec4 f0;              // brdf.dielectric_f0, spec_prob
  vec4 frame_t;         // frame.t, unused
};

VSL_INLINE PackedLightEval pack_light_eval(LightEval e) {
  PackedLightEval p;
  p.base_metallic = vec4(e.brdf.base_color, e.brdf.metallic);
  p.alphas_f90 = vec4(e.brdf.alpha_t, e.brdf.alpha_b, e.brdf.dielectric_f90, 0.0f);
  p.f0 = vec4(e.brdf.dielectric_f0, e.spec_prob);
  p.frame_t = vec4(e.frame.t, 0.0f);
  return p;
}

// Exactly light_eval(L) when p = pack_light_eval(light_eval(L)).
VSL_INLINE LightEval unpack_light_eval(VslLight L, PackedLightEval p) {
  LightEval e;
  e.L = L;
  e.kind = light_kind(L);
  e.n = vec3(L.n_kind);
  e.brdf.base_color = vec3(p.base_metallic);
  e.brdf.metallic = p.base_metallic.w;
  e.brdf.alpha_t = p.alphas_f90.x;
  e.brdf.alpha_b = p.alphas_f90.y;
  e.brdf.dielectric_f90 = p.alphas_f90.z;
  e.brdf.dielectric_f0 = vec3(p.f0);
  e.frame.n = e.n;
  e.frame.t = vec3(p.frame_t);
  e.frame.b = cross(e.frame.n, e.frame.t);
  e.w_in = e.kind == VL_SURFACE ? vec3(L.w_in) : e.n;
  e.spec_prob = p.f0.w;
  return e;
}

// The lobe of a light with no BRDF toward w_out: a point's 1 / (4 pi), a
// spot's cone. Apart from emission_lobe, which holds two BRDF evaluations
// that a CPU driver would run beside it (it runs every branch).
VSL_INLINE float point_lobe(LightEval e, vec3 w_out) {
  if (e.kind != VL_SPOT) return 0.25f * float(VSL_INV_PI);
  return spot_attenuation(e.n, e.L.base.x, e.L.base.y, w_out) / spot_integral(e.L.base.x, e.L.base.y);
}

// The light's emission lobe toward unit w_out (away from p): radiance-like
// factor f_p(w_in, w_out) cos_p for surface lights, and the emission pattern
// normalised to integrate to 1 for the sources (so Phi times it is the
// radiant intensity). diffuse_only keeps only the Lambert part of a surface
// light's BRDF (the practical instant-radiosity approximation), as it is
// weighted inside the full BRDF, so the diffuse-only lobe is never larger.
VSL_INLINE vec3 emission_lobe(LightEval e, vec3 w_out, bool diffuse_only) {
  float c = dot(e.n, w_out);
  if (e.kind == VL_SURFACE) {
    if (c <= 0.0f) return vec3(0.0f);
    if (diffuse_only) return brdf_eval_diffuse(e.brdf, e.frame, e.w_in, w_out) * c;
    return brdf_eval(e.brdf, e.frame, e.w_in, w_out) * c;
  }
  if (e.kind == VL_AREA) return vec3(max(c, 0.0f) * float(VSL_INV_PI));
  if (e.kind == VL_POINT || e.kind == VL_SPOT) return vec3(point_lobe(e, w_out));
  return vec3(0.0f);  // directional lights have no point lobe
}

// The integrand of both estimators for direction w from x toward the light:
// F(w) = f_x(w_o, w) cos_x * lobe_p(-w).
VSL_INLINE vec3 light_integrand(Receiver r, LightEval e, vec3 w, bool diffuse_only) {
  float cx = dot(r.frame.n, w);
  if (cx <= 0.0f) return vec3(0.0f);
  vec3 lobe = emission_lobe(e, -w, diffuse_only);
  if (lobe.x <= 0.0f && lobe.y <= 0.0f && lobe.z <= 0.0f) return vec3(0.0f);
  return brdf_eval(r.brdf, r.frame, r.w_o, w) * cx * lobe;
}

// Convenience forms for a packed light (one evaluation each).
VSL_INLINE vec3 emission_lobe(VslLight L, vec3 w_out, bool diffuse_only) {
  return emission_lobe(light_eval(L), w_out, diffuse_only);
}
VSL_INLINE vec3 light_integrand(Receiver r, VslLight L, vec3 w, bool diffuse_only) {
  return light_integrand(r, light_eval(L), w, diffuse_only);
}

VSL_END

#endif
