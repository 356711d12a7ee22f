// The virtual spherical light (METHOD.md sections 2 and 3): Phi spread over
// a sphere of radius r about p, integrated over the cone it subtends from x,
//   L = Phi / (pi r^2) * Integral_cone F(w) dw,   F = f_x cos_x * lobe_p(-w),
// estimated with three strategies (cone, BRDF at x, lobe at p) combined by
// the balance heuristic, one sample of each per iteration.
#ifndef VSL_SHARED_VSL_H
#define VSL_SHARED_VSL_H

#include "shared/config.h"
#include "shared/random.h"
#include "shared/vpl.h"

VSL_BEGIN


// The cone from x toward the light's sphere: axis, sin^2(a). Inside the
// sphere (d <= r) it is the hemisphere about the axis (sin^2 = 1), which keeps
// the result continuous across d = r. At d = 0 the axis is the normal.
VSL_INLINE float vsl_cone(Receiver r, VslLight L, OUT(vec3) axis) {
  vec3 d = vec3(L.p_radius) - r.x;
  float d2 = dot(d, d);
  float r2 = L.p_radius.w * L.p_radius.w;
  if (d2 <= 1e-30f * max(r2, 1e-30f)) {
    axis = r.frame.n;
    return 1.0f;
  }
  axis = d * inversesqrt(d2);
  return d2 <= r2 ? 1.0f : r2 / d2;
}

// The width of the BRDF's sharpest feature as a solid angle: the GGX lobe,
// ~4 pi alpha_t alpha_b, capped at the hemisphere. Sized from the specular
// lobe whatever its weight: a glTF plastic (F0 = 0.04) at roughness 0.1 puts
// only a few percent of its albedo in the highlight, but the highlight is
// 1e-3 sr wide, and a cone much wider than that needs more than one sample
// (and all three strategies) not to speckle. A surface with no specular
// lobe at all (metallic 0, specular factor 0) is the hemisphere.
VSL_INLINE float lobe_solid_angle(BrdfParams b) {
  if (b.metallic <= 0.0f && b.dielectric_f90 <= 0.0f) return 2.0f * float(VSL_PI);
  float a2 = b.alpha_t * b.alpha_b;
  return clamp(4.0f * float(VSL_PI) * a2, 1e-8f, 2.0f * float(VSL_PI));
}

// The narrower of the two lobes (receiver, and the light's for surface lights).
VSL_INLINE float vsl_lobe_min(Receiver r, LightEval e) {
  float lobe = lobe_solid_angle(r.brdf);
  if (e.kind == VL_SURFACE) lobe = min(lobe, lobe_solid_angle(e.brdf));
  return lobe;
}

// Iterations for a cone of solid angle omega (rounded): 1 when the cone is narrower
// than both lobes, growing with the square root of how many lobe-widths fit
// in it, times the user's multiplier, at most VSL_MAX_SAMPLES.
VSL_INLINE uint vsl_sample_count(Receiver r, LightEval e, float sin2_a, float multiplier) {
  float omega = cone_solid_angle(sin2_a);
  float lobe = vsl_lobe_min(r, e);
  float n = multiplier * (1.0f + 2.0f * sqrt(omega / lobe));
  return uint(clamp(floor(n + 0.5f), 1.0f, float(VSL_MAX_SAMPLES)));
}

VSL_INLINE uint vsl_sample_count(Receiver r, VslLight L, float sin2_a, float multiplier) {
  return vsl_sample_count(r, light_eval(L), sin2_a, multiplier);
}

// Balance-heuristic weight denominator for a direction already in the cone.
VSL_INLINE float vsl_pdf_sum(Receiver r, LightEval e, vec3 w, float pdf_cone) {
  return pdf_cone + brdf_pdf(r.brdf, r.frame, r.w_o, w) + emission_pdf(e, -w);
}

// The authors' crease normalisation (vsl.fx, effectiveLightArea): where
// the receiver's plane cuts the light's disc (radius r in the light's tangent
// plane), Phi is divided by the part of the disc on the centre's side of the
// cut, not by pi r^2, so that light spread behind the receiver's plane is not
// lost. h is the distance within the light's plane from its centre to the
// cut; the segment on the centre's side has area
// r^2 (t sqrt(1 - t^2) + asin(t) + pi / 2), t = h / r, from pi r^2 / 2 at
// h = 0 to pi r^2 at h = r. Parallel planes (|n_p . n_x| > 0.995) never cut.
VSL_INLINE float vsl_light_area(Receiver r, LightEval e) {
  float radius = e.L.p_radius.w;
  float full = float(VSL_PI) * radius * radius;
  if (e.kind != VL_SURFACE && e.kind != VL_AREA) return full;
  float c = dot(e.n, r.frame.n);
  float s2 = 1.0f - c * c;
  if (s2 < 0.01f) return full;
  float l = abs(dot(r.frame.n, vec3(e.L.p_radius) - r.x));  // centre's height over the receiver's plane
  float t = l * inversesqrt(s2) / radius;
  if (t >= 1.0f) return full;
  return radius * radius * (t * sqrt(max(1.0f - t * t, 0.0f)) + asin(t) + 0.5f * float(VSL_PI));
}

// The VSL contribution without visibility. `samples` iterations (see
// vsl_sample_count); `stream` selects the deterministic sample sequence (the
// caller hashes pixel, light and seed into it); `crease`: normalise by
// vsl_light_area instead of pi r^2.
VSL_INLINE vec3 vsl_contribution(Receiver r, LightEval e, uint samples, uint stream, bool crease) {
  VslLight L = e.L;
  if (e.kind == VL_DIRECTIONAL) return vpl_contribution(r, L, false, 0.0f);
  float radius = L.p_radius.w;
  vec3 axis;
  float sin2 = vsl_cone(r, L, axis);
  // r = 0 is the VPL itself.
  if (!(radius > 0.0f)) return vpl_contribution(r, L, false, 0.0f);
  // The authors' early-out on facing (vsl.fx): a light and a receiver that
  // face away from each other as seen from the sphere's centre exchange
  // nothing. The sphere reaches past both planes, so without it a light on
  // one side of a thin wall (or on the top of a shelf, or around a convex
  // edge) lights the other side whenever the receiver is within r. The
  // margin (VSL_FACING_MARGIN of the distance) keeps rounding from letting
  // pairs on one zero-thickness surface (a light on a roof's top, a receiver
  // on the ceiling under it) through: their integrand is not zero.
  if (e.kind == VL_SURFACE || e.kind == VL_AREA) {
    vec3 to_light = vec3(L.p_radius) - r.x;
    float margin = float(VSL_FACING_MARGIN) * length(to_light);
    if (dot(r.frame.n, to_light) <= margin || dot(e.n, to_light) >= -margin) return vec3(0.0f);
  }
  vec3 phi = vec3(L.phi);
  float norm = 1.0f / (crease ? vsl_light_area(r, e) : float(VSL_PI) * radius * radius);
  float omega = cone_solid_angle(sin2);
  if (sin2 <= float(VSL_FAR_SIN2)) return phi * norm * omega * light_integrand(r, e, axis, false);

  float pdf_cone = 1.0f / omega;
  vec3 off_c = hash_unit3(stream);
  if (omega < float(VSL_CONE_ONLY) * vsl_lobe_min(r, e)) {
    vec3 sum1 = vec3(0.0f);
    for (uint k = 0u; k < samples; ++k)
      sum1 += light_integrand(r, e, cone_sample(axis, sin2, vec2(r3_point(k, off_c))), false);
    return phi * norm * omega * sum1 / float(max(samples, 1u));
  }
  vec3 off_x = hash_unit3(stream ^ 0x68bc21ebu);
  vec3 off_p = hash_unit3(stream ^ 0x02e5be93u);
  vec3 sum = vec3(0.0f);
  for (uint k = 0u; k < samples; ++k) {
    // 1. Uniform in the cone.
    vec3 w = cone_sample(axis, sin2, vec2(r3_point(k, off_c)));
    vec3 f = light_integrand(r, e, w, false);
    if (f.x > 0.0f || f.y > 0.0f || f.z > 0.0f) sum += f / vsl_pdf_sum(r, e, w, pdf_cone);
    // 2. The receiver's BRDF, rejected outside the cone.
    if (brdf_sample(r.brdf, r.frame, r.w_o, r3_point(k, off_x), w) && cone_contains(axis, sin2, w)) {
      f = light_integrand(r, e, w, false);
      if (f.x > 0.0f || f.y > 0.0f || f.z > 0.0f) sum += f / vsl_pdf_sum(r, e, w, pdf_cone);
    }
    // 3. The light's lobe, reversed, rejected outside the cone.
    vec3 w_out;
    if (emission_sample(e, r3_point(k, off_p), w_out) && cone_contains(axis, sin2, -w_out)) {
      w = -w_out;
      f = light_integrand(r, e, w, false);
      if (f.x > 0.0f || f.y > 0.0f || f.z > 0.0f) sum += f / vsl_pdf_sum(r, e, w, pdf_cone);
    }
  }
  return phi * norm * sum / float(max(samples, 1u));
}

VSL_INLINE vec3 vsl_contribution(Receiver r, LightEval e, uint samples, uint stream) {
  return vsl_contribution(r, e, samples, stream, false);
}

VSL_INLINE vec3 vsl_contribution(Receiver r, VslLight L, uint samples, uint stream) {
  return vsl_contribution(r, light_eval(L), samples, stream, false);
}

VSL_END

#endif
