// glTF 2.0 metallic-roughness BRDF (glTF spec, Appendix B): Lambert diffuse,
// GGX distribution with the height-correlated Smith visibility, Schlick
// Fresnel, KHR_materials_anisotropy (alpha_t = mix(alpha, 1, strength^2)),
// KHR_materials_ior and KHR_materials_specular for the dielectric F0.
// Evaluation only here; sampling and pdfs come with the light tracer.
#ifndef VSL_SHARED_BRDF_H
#define VSL_SHARED_BRDF_H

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

// Below this alpha the GGX lobe is narrower than float32 can evaluate
// stably (METHOD.md section 9); such surfaces are treated as this sharp.
#define VSL_MIN_ALPHA 1e-4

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
    // Any unit vector orthogonal to n (Duff et al. 2017).
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float b = n.x * n.y * a;
    t = vec3(1.0f + s * n.x * n.x * a, s * b, -s * n.x);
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
// (th/at)^2 + (bh/ab)^2 + nh^2 avoids the 1 - nh^2 cancellation.
VSL_INLINE float ggx_d(float th, float bh, float nh, float at, float ab) {
  float x = th / at;
  float y = bh / ab;
  float d = x * x + y * y + nh * nh;
  return float(VSL_INV_PI) / (at * ab * d * d);
}

// Height-correlated Smith visibility V = G / (4 |n.l| |n.v|).
VSL_INLINE float smith_v(float tv, float bv, float nv, float tl, float bl, float nl, float at,
                         float ab) {
  float lv = nl * length(vec3(at * tv, ab * bv, nv));
  float ll = nv * length(vec3(at * tl, ab * bl, nl));
  return 0.5f / max(lv + ll, 1e-30f);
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
  float specular = d * v;
  float schlick = pow(1.0f - vh, 5.0f);
  vec3 diffuse = p.base_color * float(VSL_INV_PI);
  vec3 f_metal = p.base_color + (vec3(1.0f) - p.base_color) * schlick;
  vec3 f_diel = p.dielectric_f0 + (vec3(p.dielectric_f90) - p.dielectric_f0) * schlick;
  vec3 dielectric = mix(diffuse, vec3(specular), f_diel);
  vec3 metal = f_metal * specular;
  return mix(dielectric, metal, p.metallic);
}

VSL_END

#endif
