// glTF 2.0 metallic-roughness BRDF (glTF spec, Appendix B): Lambert diffuse,
// GGX distribution with the height-correlated Smith visibility, Schlick
// Fresnel, KHR_materials_anisotropy (alpha_t = mix(alpha, 1, strength^2)),
// KHR_materials_ior and KHR_materials_specular for the dielectric F0.
// Sampling: a lobe is chosen by its approximate weight, then GGX visible
// normals (Heitz 2018) for the specular lobe or cosine for the diffuse one;
// brdf_pdf is the density of that whole procedure (both lobes).
#ifndef VSL_SHARED_BRDF_H
#define VSL_SHARED_BRDF_H

#include "shared/basis.h"
#include "shared/config.h"
#include "shared/lang.h"

VSL_BEGIN

struct BrdfParams {
  vec3 base_color;
  float metallic;
  float alpha_t;  // GGX alpha along the anisotropy direction t
  float alpha_b;  // GGX alpha along b = cross(n, t)
  vec3 dielectric_f0;
  float dielectric_f90;
};

// A shading frame: n, and the anisotropy direction t with b completing it.
struct Frame {
  vec3 t;
  vec3 b;
  vec3 n;
};

// Schlick's (1 - c)^5 by multiplication: pow() costs an exp2 and a log2
// on CPU drivers such as lavapipe.
VSL_INLINE float schlick_weight(float c) {
  float m = clamp(1.0f - c, 0.0f, 1.0f);
  float m2 = m * m;
  return m2 * m2 * m;
}


VSL_INLINE BrdfParams make_brdf_params(vec3 base_color, float metallic, float roughness,
                                       float anisotropy, float ior, float specular,
                                       vec3 specular_color) {
  BrdfParams p;
  p.base_color = base_color;
  p.metallic = clamp(metallic, 0.0f, 1.0f);
  float alpha = max(roughness * roughness, float(VSL_MIN_ALPHA));
  p.alpha_b = alpha;
  p.alpha_t = mix(alpha, 1.0f, anisotropy * anisotropy);
  float r = (ior - 1.0f) / (ior + 1.0f);
  p.dielectric_f0 = min(vec3(r * r) * specular_color, vec3(1.0f)) * specular;
  p.dielectric_f90 = specular;
  return p;
}

// Frame from a normal, a tangent and the anisotropy rotation (radians, CCW
// from t toward b, as KHR_materials_anisotropy defines it).
VSL_INLINE Frame make_frame(vec3 n, vec3 tangent, float bitangent_sign, float rotation) {
  Frame f;
  f.n = n;
  vec3 t = tangent - n * dot(n, tangent);
  float tl = dot(t, t);
  if (tl < 1e-12f) {
    // Any unit vector orthogonal to n.
    vec3 unused;
    orthonormal_basis(n, t, unused);
  } else {
    t = t * inversesqrt(tl);
  }
  vec3 b = cross(n, t) * bitangent_sign;
  float c = cos(rotation);
  float s = sin(rotation);
  f.t = c * t + s * b;
  f.b = cross(f.n, f.t);
  return f;
}

// GGX (Trowbridge-Reitz) anisotropic D with h in the local frame. The form
// (th/at)^2 + (bh/ab)^2 + nh^2 avoids the 1 - nh^2 cancellation; it is
// scaled by (at ab)^2 so that D costs one division (a CPU driver's divisions
// cost ten multiplications each; at, ab >= VSL_MIN_ALPHA keeps the scaled
// terms above float's smallest normal).
VSL_INLINE float ggx_d(float th, float bh, float nh, float at, float ab) {
  float a2 = at * ab;
  float x = th * ab;
  float y = bh * at;
  float z = nh * a2;
  float d = x * x + y * y + z * z;
  return float(VSL_INV_PI) * (a2 * a2 * a2) / (d * d);
}

// Height-correlated Smith visibility V = G / (4 |n.l| |n.v|).
VSL_INLINE float smith_v(float tv, float bv, float nv, float tl, float bl, float nl, float at,
                         float ab) {
  float lv = nl * length(vec3(at * tv, ab * bv, nv));
  float ll = nv * length(vec3(at * tl, ab * bl, nl));
  return 0.5f / max(lv + ll, 1e-30f);
}

// The glTF mix of the lobes: Lambert and the specular term D V under the
// dielectric's Fresnel, the metal's Fresnel-tinted specular, by metallic.
VSL_INLINE vec3 brdf_mix(BrdfParams p, float specular, float vh) {
  float schlick = schlick_weight(vh);
  vec3 diffuse = p.base_color * float(VSL_INV_PI);
  vec3 f_metal = p.base_color + (vec3(1.0f) - p.base_color) * schlick;
  vec3 f_diel = p.dielectric_f0 + (vec3(p.dielectric_f90) - p.dielectric_f0) * schlick;
  vec3 dielectric = mix(diffuse, vec3(specular), f_diel);
  vec3 metal = f_metal * specular;
  return mix(dielectric, metal, p.metallic);
}

// f(w_o, w_i), both unit and pointing away from the surface. Zero below the
// horizon of either direction.
VSL_INLINE vec3 brdf_eval(BrdfParams p, Frame f, vec3 w_o, vec3 w_i) {
  float nl = dot(f.n, w_i);
  float nv = dot(f.n, w_o);
  if (nl <= 0.0f || nv <= 0.0f) return vec3(0.0f);
  vec3 h = w_o + w_i;
  float hl = length(h);
  if (hl < 1e-12f) return vec3(0.0f);
  h = h / hl;
  float vh = clamp(dot(w_o, h), 0.0f, 1.0f);
  float d = ggx_d(dot(f.t, h), dot(f.b, h), dot(f.n, h), p.alpha_t, p.alpha_b);
  float v = smith_v(dot(f.t, w_o), dot(f.b, w_o), nv, dot(f.t, w_i), dot(f.b, w_i), nl,
                    p.alpha_t, p.alpha_b);
  return brdf_mix(p, d * v, vh);
}

// The diffuse part of brdf_eval alone: (1 - metallic)(1 - F) base / pi, the
// Lambert term as it appears inside the full BRDF, so it never exceeds it.
VSL_INLINE vec3 brdf_eval_diffuse(BrdfParams p, Frame f, vec3 w_o, vec3 w_i) {
  if (dot(f.n, w_i) <= 0.0f || dot(f.n, w_o) <= 0.0f) return vec3(0.0f);
  vec3 h = w_o + w_i;
  float hl = length(h);
  float vh = hl > 1e-12f ? clamp(dot(w_o, h / hl), 0.0f, 1.0f) : 0.0f;
  float schlick = schlick_weight(vh);
  vec3 f_diel = p.dielectric_f0 + (vec3(p.dielectric_f90) - p.dielectric_f0) * schlick;
  return (vec3(1.0f) - f_diel) * p.base_color * ((1.0f - p.metallic) * float(VSL_INV_PI));
}

// Smith G1 for direction v in the local frame (tv, bv, nv), nv > 0.
VSL_INLINE float smith_g1(float tv, float bv, float nv, float at, float ab) {
  float s = at * at * tv * tv + ab * ab * bv * bv;
  return 2.0f * nv / (nv + sqrt(nv * nv + s));
}

VSL_INLINE float max3(vec3 v) { return max(v.x, max(v.y, v.z)); }

// Probability of picking the specular lobe, from the lobes' albedo guesses
// (Schlick at the view angle for the specular, the base colour for diffuse).
VSL_INLINE float specular_probability(BrdfParams p, float nv) {
  float schlick = schlick_weight(nv);
  vec3 fd = p.dielectric_f0 + (vec3(p.dielectric_f90) - p.dielectric_f0) * schlick;
  float ws = mix(max3(fd), 1.0f, p.metallic);
  float wd = (1.0f - p.metallic) * (1.0f - max3(fd)) * max3(p.base_color);
  float total = ws + wd;
  return total > 0.0f ? ws / total : 1.0f;
}

// The GGX visible-normal sampler (Heitz 2018) in two halves: the view
// stretched to the hemisphere configuration with its disk frame, which
// depends on the view only, and the warp of a disk point (p1, p2) to a
// local half vector.
struct VndfFrame {
  vec3 vh, t1, t2;
};

VSL_INLINE VndfFrame vndf_frame(vec3 vl, float at, float ab) {
  VndfFrame v;
  v.vh = normalize(vec3(at * vl.x, ab * vl.y, vl.z));
  float lensq = v.vh.x * v.vh.x + v.vh.y * v.vh.y;
  v.t1 = lensq > 1e-14f ? vec3(-v.vh.y, v.vh.x, 0.0f) * inversesqrt(lensq) : vec3(1.0f, 0.0f, 0.0f);
  v.t2 = cross(v.vh, v.t1);
  return v;
}

VSL_INLINE vec3 vndf_warp(VndfFrame v, float at, float ab, float p1, float p2) {
  // The disk point warped toward the visible half, lifted, unstretched.
  float s = 0.5f * (1.0f + v.vh.z);
  p2 = (1.0f - s) * sqrt(max(0.0f, 1.0f - p1 * p1)) + s * p2;
  vec3 nh = v.t1 * p1 + v.t2 * p2 + v.vh * sqrt(max(0.0f, 1.0f - p1 * p1 - p2 * p2));
  return normalize(vec3(at * nh.x, ab * nh.y, max(1e-7f, nh.z)));
}

// GGX visible normal in the local frame for view vl (vl.z > 0); u in [0,1)^2.
VSL_INLINE vec3 sample_ggx_vndf(vec3 vl, float at, float ab, vec2 u) {
  float r = sqrt(u.x);
  float phi = 2.0f * float(VSL_PI) * u.y;
  return vndf_warp(vndf_frame(vl, at, ab), at, ab, r * cos(phi), r * sin(phi));
}

// Density over directions of brdf_sample, for unit w_o and w_i.
VSL_INLINE float brdf_pdf(BrdfParams p, Frame f, vec3 w_o, vec3 w_i) {
  float nv = dot(f.n, w_o);
  float nl = dot(f.n, w_i);
  if (nv <= 0.0f || nl <= 0.0f) return 0.0f;
  float ps = specular_probability(p, nv);
  float pdf = (1.0f - ps) * nl * float(VSL_INV_PI);
  vec3 h = w_o + w_i;
  float hl = length(h);
  if (hl > 1e-12f && ps > 0.0f) {
    h = h / hl;
    float d = ggx_d(dot(f.t, h), dot(f.b, h), dot(f.n, h), p.alpha_t, p.alpha_b);
    float g1 = smith_g1(dot(f.t, w_o), dot(f.b, w_o), nv, p.alpha_t, p.alpha_b);
    // D_v(h) / (4 w_o.h) with D_v = G1 max(0, w_o.h) D / n.w_o.
    pdf += ps * g1 * d / (4.0f * nv);
  }
  return pdf;
}

// brdf_eval and brdf_pdf at once, sharing h, D and the view's Smith term;
// ps = specular_probability(p, n . w_o), which depends on the view only.
// vl: w_o in the frame (t, b, n); len_v: |(alpha_t vl.x, alpha_b vl.y, vl.z)|;
// inv_g: 1 / (vl.z + len_v), G1(w_o)'s denominator. All three depend on the
// view only, so a caller that evaluates one view toward many directions
// passes them in (a CPU driver hoists nothing out of a loop).
VSL_INLINE vec3 brdf_eval_pdf_view(CREF(BrdfParams) p, CREF(Frame) f, vec3 w_o, vec3 vl, float len_v, float inv_g,
                                   vec3 w_i, float ps, OUT(float) pdf) {
  pdf = 0.0f;
  float nl = dot(f.n, w_i);
  float nv = vl.z;
  if (nl <= 0.0f || nv <= 0.0f) return vec3(0.0f);
  // nl, nv > 0 keep w_o + w_i away from 0.
  vec3 h = normalize(w_o + w_i);
  float vh = clamp(dot(w_o, h), 0.0f, 1.0f);
  float d = ggx_d(dot(f.t, h), dot(f.b, h), dot(f.n, h), p.alpha_t, p.alpha_b);
  float len_l = length(vec3(p.alpha_t * dot(f.t, w_i), p.alpha_b * dot(f.b, w_i), nl));
  float v = 0.5f / max(nl * len_v + nv * len_l, 1e-30f);
  // The VNDF density D_v(h) / (4 w_o.h) = G1(w_o) D / (4 nv), G1 = 2 nv / (nv + len_v).
  pdf = (1.0f - ps) * nl * float(VSL_INV_PI) + ps * d * (0.5f * inv_g);
  return brdf_mix(p, d * v, vh);
}

VSL_INLINE vec3 brdf_view_local(Frame f, vec3 w_o) { return vec3(dot(f.t, w_o), dot(f.b, w_o), dot(f.n, w_o)); }

VSL_INLINE float brdf_view_length(BrdfParams p, vec3 vl) {
  return length(vec3(p.alpha_t * vl.x, p.alpha_b * vl.y, vl.z));
}

// inv_g of brdf_eval_pdf_view (0 below the horizon, where nothing is evaluated).
VSL_INLINE float brdf_view_inv_g(vec3 vl, float len_v) { return vl.z > 0.0f ? 1.0f / (vl.z + len_v) : 0.0f; }

// Samples w_i with density brdf_pdf; u in [0,1)^3 (x picks the lobe). Returns
// false when the sample falls below the horizon (it then carries no weight).
VSL_INLINE bool brdf_sample(BrdfParams p, Frame f, vec3 w_o, vec3 u, OUT(vec3) w_i) {
  float nv = dot(f.n, w_o);
  w_i = f.n;
  if (nv <= 0.0f) return false;
  float ps = specular_probability(p, nv);
  if (u.x < ps) {
    vec3 vl = vec3(dot(f.t, w_o), dot(f.b, w_o), nv);
    vec3 hl = sample_ggx_vndf(vl, p.alpha_t, p.alpha_b, vec2(u.y, u.z));
    vec3 h = f.t * hl.x + f.b * hl.y + f.n * hl.z;
    w_i = normalize(2.0f * dot(w_o, h) * h - w_o);
  } else {
    // Cosine-weighted hemisphere (Malley).
    float r = sqrt(u.y);
    float phi = 2.0f * float(VSL_PI) * u.z;
    float z = sqrt(max(0.0f, 1.0f - u.y));
    w_i = normalize(f.t * (r * cos(phi)) + f.b * (r * sin(phi)) + f.n * z);
  }
  return dot(f.n, w_i) > 0.0f;
}

VSL_END

#endif
