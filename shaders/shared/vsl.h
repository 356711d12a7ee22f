// The virtual spherical light (docs/method.md sections 2 and 3): Phi spread over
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

// The narrower of the two lobes (receiver, of width receiver_width, and the
// light's for surface lights).
VSL_INLINE float vsl_lobe_min(float receiver_width, LightEval e) {
  float lobe = receiver_width;
  if (e.kind == VL_SURFACE) lobe = min(lobe, lobe_solid_angle(e.brdf));
  return lobe;
}

VSL_INLINE float vsl_lobe_min(Receiver r, LightEval e) { return vsl_lobe_min(lobe_solid_angle(r.brdf), e); }

// Iterations for a cone of solid angle omega (rounded): 1 when the cone is narrower
// than both lobes, growing with the square root of how many lobe-widths fit
// in it, times the user's multiplier, at most VSL_MAX_SAMPLES.
VSL_INLINE uint vsl_sample_count(float receiver_width, LightEval e, float sin2_a, float multiplier) {
  float omega = cone_solid_angle(sin2_a);
  float lobe = vsl_lobe_min(receiver_width, e);
  float n = multiplier * (1.0f + 2.0f * sqrt(omega / lobe));
  return uint(clamp(floor(n + 0.5f), 1.0f, float(VSL_MAX_SAMPLES)));
}

VSL_INLINE uint vsl_sample_count(Receiver r, LightEval e, float sin2_a, float multiplier) {
  return vsl_sample_count(lobe_solid_angle(r.brdf), e, sin2_a, multiplier);
}

VSL_INLINE uint vsl_sample_count(Receiver r, VslLight L, float sin2_a, float multiplier) {
  return vsl_sample_count(r, light_eval(L), sin2_a, multiplier);
}

// Whether vsl_contribution combines the three strategies for a light with
// a sphere (r > 0, not directional) whose cone has sin^2 = sin2_a: not for
// a far cone (one direction) nor for one much narrower than both lobes
// (uniform cone samples). receiver_width: lobe_solid_angle of the receiver.
VSL_INLINE bool vsl_balance(float receiver_width, LightEval e, float sin2_a) {
  return sin2_a > float(VSL_FAR_SIN2) &&
         !(cone_solid_angle(sin2_a) < float(VSL_CONE_ONLY) * vsl_lobe_min(receiver_width, e));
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

// The authors' early-out on facing (vsl.fx): a light and a receiver that
// face away from each other as seen from the sphere's centre exchange
// nothing. The sphere reaches past both planes, so without it a light on
// one side of a thin wall (or on the top of a shelf, or around a convex
// edge) lights the other side whenever the receiver is within r. The
// margin (VSL_FACING_MARGIN of the distance) keeps rounding from letting
// pairs on one zero-thickness surface (a light on a roof's top, a receiver
// on the ceiling under it) through: their integrand is not zero. Only
// lights on surfaces (and area emitters) have a plane to face with.
VSL_INLINE bool vsl_facing(Receiver r, VslLight L) {
  if (!light_has_brdf(light_kind(L)) || !(L.p_radius.w > 0.0f)) return true;
  vec3 to_light = vec3(L.p_radius) - r.x;
  float margin = float(VSL_FACING_MARGIN) * length(to_light);
  return dot(r.frame.n, to_light) > margin && dot(vec3(L.n_kind), to_light) < -margin;
}

// What a BRDF strategy samples from, built once per (pixel, light) for the
// light's side and once per pixel for the receiver's (receiver_lobe): the
// shading frame, the view, the lobe choice, the lobe's width, the view's
// Smith length (brdf_eval_pdf_view) and the GGX visible-normal sampler's
// stretched view and disk frame (sample_ggx_vndf).
struct LobeSampler {
  Frame f;
  vec3 w_o;
  vec3 vl;  // w_o in the frame; vl.z = n . w_o
  float alpha_t, alpha_b, ps, len_v, inv_g, width;
  VndfFrame vndf;
};

VSL_INLINE LobeSampler lobe_sampler(BrdfParams p, Frame f, vec3 w_o, float ps) {
  LobeSampler l;
  l.f = f;
  l.w_o = w_o;
  l.alpha_t = p.alpha_t;
  l.alpha_b = p.alpha_b;
  l.ps = ps;
  l.vl = brdf_view_local(f, w_o);
  l.len_v = brdf_view_length(p, l.vl);
  l.inv_g = brdf_view_inv_g(l.vl, l.len_v);
  l.width = lobe_solid_angle(p);
  l.vndf = vndf_frame(l.vl, p.alpha_t, p.alpha_b);
  return l;
}

// The receiver's side, which depends on the pixel only: the columns build it
// once per pixel, outside their loop over lights.
VSL_INLINE LobeSampler receiver_lobe(Receiver r) {
  return lobe_sampler(r.brdf, r.frame, r.w_o, specular_probability(r.brdf, dot(r.frame.n, r.w_o)));
}

// The value and density of the lobe l at w_i.
VSL_INLINE vec3 lobe_eval_pdf(CREF(BrdfParams) p, CREF(LobeSampler) l, vec3 w_i, OUT(float) pdf) {
  return brdf_eval_pdf_view(p, l.f, l.w_o, l.vl, l.len_v, l.inv_g, w_i, l.ps, pdf);
}

// One direction of strategy s for u in [0,1)^3: 0, uniform in the cone
// (u.xy); 1, the receiver's BRDF (lx); 2, the light's lobe (lp), reversed
// (the BRDF strategies: u.x picks the lobe, GGX visible normals or cosine
// from u.yz). The three share one frame, one sin/cos and one normalisation:
// a CPU driver runs every branch of a shader, so the shader must hold one
// sampler, not three. False when a BRDF sample falls below its horizon or
// outside the cone (it then carries no weight). Strategy 0 equals
// cone_sample, 1 and 2 brdf_sample.
VSL_INLINE bool vsl_direction(CREF(LobeSampler) lx, CREF(LobeSampler) lp, vec3 axis, float sin2, int s, vec3 u,
                              OUT(vec3) w) {
  bool light_side = s == 2;
  CREF(LobeSampler) l = light_side ? lp : lx;
  bool cone = s == 0;
  bool vndf = !cone && u.x < l.ps;
  vec3 t = l.f.t;
  vec3 b = l.f.b;
  vec3 n = l.f.n;
  if (cone) {
    orthonormal_basis(axis, t, b);
    n = axis;
  }
  float omc = u.x * cone_one_minus_cos(sin2);
  // (rho, z): the cone's (sin, cos) of theta, or the disk radius of the
  // cosine and VNDF samplers and the cosine sample's height.
  float rho = cone ? sqrt(max(omc * (2.0f - omc), 0.0f)) : sqrt(u.y);
  float z = cone ? 1.0f - omc : sqrt(max(0.0f, 1.0f - u.y));
  float phi = 2.0f * float(VSL_PI) * (cone ? u.y : u.z);
  float p1 = rho * cos(phi);
  float p2 = rho * sin(phi);
  vec3 local = vec3(p1, p2, z);
  if (vndf) local = vndf_warp(l.vndf, l.alpha_t, l.alpha_b, p1, p2);  // sample_ggx_vndf's
  w = normalize(t * local.x + b * local.y + n * local.z);
  if (vndf) w = normalize(2.0f * dot(l.w_o, w) * w - l.w_o);
  if (cone) {
    // cone_rim_fix's cheap form: rounding puts about 2e-5 of a sin^2 = 1e-6
    // cone's samples just outside cone_contains, and far fewer of a wider
    // one's; such a sample takes the axis, which keeps every cone sample
    // inside cone_contains (the balance heuristic's weights rely on it)
    // for one test instead of two and a normalisation.
    if (!cone_contains(axis, sin2, w)) w = axis;
    return true;
  }
  bool above = l.vl.z > 0.0f && dot(l.f.n, w) > 0.0f;
  if (light_side) w = -w;
  return above && cone_contains(axis, sin2, w);
}

// The VSL contribution without visibility. `samples` iterations (see
// vsl_sample_count); `stream` selects the deterministic sample sequence (the
// caller hashes pixel, light and seed into it); `crease`: normalise by
// vsl_light_area instead of pi r^2. Every case is one loop over single
// directions, each costing one BRDF evaluation per side:
//   - a directional light, a VPL (r = 0) and a far cone (sin^2 a <=
//     VSL_FAR_SIN2): one direction, the centre's (F(w_c) Omega for the cone);
//   - a cone much narrower than both lobes: `samples` uniform cone samples;
//   - otherwise `samples` rounds of the cone and of each BRDF strategy whose
//     lobe is at most VSL_STRATEGY_WIDTH times the cone (point and spot
//     lights' lobes are never sampled), under the balance heuristic.
// cone_only: the caller knows the pair is no balance-heuristic case (the
// columns' tiles, shared/tile_cull.h); as a constant it leaves the BRDF
// strategies' code out of the shader, which a CPU driver runs whether or not
// a pair needs it. The result is the same, as the pair takes that path anyway.
// lx: receiver_lobe(r).
VSL_INLINE vec3 vsl_contribution(CREF(Receiver) r, CREF(LobeSampler) lx, CREF(LightEval) e, uint samples,
                                  uint stream, bool crease, bool cone_only) {
  CREF(VslLight) L = e.L;
  float radius = L.p_radius.w;
  bool directional = e.kind == VL_DIRECTIONAL;
  vec3 axis;
  float sin2 = vsl_cone(r, L, axis);
  float omega = cone_solid_angle(sin2);
  vec3 to_light = vec3(L.p_radius) - r.x;
  float scale;
  bool single = true;
  bool mis = false;
  if (directional) {
    // Parallel light: Phi spread over a disk of radius extra.w.
    axis = -e.n;
    sin2 = 0.0f;
    scale = 1.0f / max(float(VSL_PI) * L.extra.w * L.extra.w, 1e-30f);
  } else if (!(radius > 0.0f)) {
    // r = 0 is the VPL itself.
    float d2 = dot(to_light, to_light);
    scale = d2 > 0.0f ? 1.0f / d2 : 0.0f;
  } else {
    scale = 1.0f / (crease ? vsl_light_area(r, e) : float(VSL_PI) * radius * radius);
    if (!vsl_facing(r, L)) return vec3(0.0f);
    single = sin2 <= float(VSL_FAR_SIN2);
    mis = !cone_only && vsl_balance(lx.width, e, sin2);
    scale *= mis ? 1.0f / float(max(samples, 1u)) : omega / float(single ? 1u : max(samples, 1u));
  }
  // A BRDF strategy whose lobe is much wider than the cone lands in it
  // rarely: it is left out of the rounds and of the balance heuristic (the
  // cone's samples cover the whole cone, so the estimate stays unbiased).
  LobeSampler lp = lobe_sampler(e.brdf, e.frame, e.w_in, e.spec_prob);
  bool use_x = omega * float(VSL_STRATEGY_WIDTH) >= lx.width;
  bool use_p = light_has_brdf(e.kind) && omega * float(VSL_STRATEGY_WIDTH) >= lp.width;
  uint strategies = 1u + (use_x ? 1u : 0u) + (use_p ? 1u : 0u);
  uint n = single ? 1u : (mis ? strategies * samples : samples);
  float pdf_cone = 1.0f / omega;
  // Only the balance heuristic needs the BRDF strategies' offsets.
  vec3 off_c = hash_unit3(stream);
  vec3 off_x = mis ? hash_unit3(stream ^ 0x68bc21ebu) : off_c;
  vec3 off_p = mis ? hash_unit3(stream ^ 0x02e5be93u) : off_c;
  vec3 sum = vec3(0.0f);
  uint k = 0u;
  int s = 0;
  // The loop's exit is tested at its bottom as well as its top: llvmpipe
  // runs a loop's body once more, every lane masked, after the last lane
  // has left at the top (docs/bench.md: 12-27 % of the columns' time on
  // six scenes); the top test alone covers n = 0.
  uint i = 0u;
  for (;;) {
    if (i >= n) break;
    vec3 u = r3_point(k, s == 0 ? off_c : (s == 1 ? off_x : off_p));
    if (single) u.x = 0.0f;  // the centre's direction
    vec3 w;
    bool ok = vsl_direction(lx, lp, axis, sin2, s, u, w);
    // F(w) = f_x cos_x lobe_p(-w), and the BRDF strategies' densities at w.
    float cx = dot(r.frame.n, w);
    float cp = -dot(e.n, w);
    bool has_brdf = light_has_brdf(e.kind);
    vec3 f = vec3(0.0f);
    float pdf_x = 0.0f;
    float pdf_p = 0.0f;
    VSL_CPU_IF(ok && cx > 0.0f && (cp > 0.0f || !has_brdf)) {
      f = lobe_eval_pdf(r.brdf, lx, w, pdf_x) * max(cx, 0.0f);
      vec3 lobe = lobe_eval_pdf(e.brdf, lp, -w, pdf_p) * max(cp, 0.0f);
      if (!has_brdf) {
        lobe = vec3(directional ? 1.0f : point_lobe(e, -w));
        pdf_p = 0.0f;
      }
      f *= lobe;
    }
    float weight = mis ? 1.0f / (pdf_cone + (use_x ? pdf_x : 0.0f) + (use_p ? pdf_p : 0.0f)) : 1.0f;
    if (ok) sum += f * weight;
    // The next strategy in use, and the next round after the last.
    s += 1;
    if (s == 1 && !use_x) s = 2;
    if (s == 2 && !use_p) s = 3;
    if (!mis || s == 3) {
      s = 0;
      k += 1u;
    }
    if (++i >= n) break;
  }
  return vec3(L.phi) * scale * sum;
}

VSL_INLINE vec3 vsl_contribution(Receiver r, LightEval e, uint samples, uint stream, bool crease) {
  return vsl_contribution(r, receiver_lobe(r), e, samples, stream, crease, false);
}

VSL_INLINE vec3 vsl_contribution(Receiver r, LightEval e, uint samples, uint stream) {
  return vsl_contribution(r, e, samples, stream, false);
}

VSL_INLINE vec3 vsl_contribution(Receiver r, VslLight L, uint samples, uint stream) {
  return vsl_contribution(r, light_eval(L), samples, stream, false);
}

VSL_END

#endif
