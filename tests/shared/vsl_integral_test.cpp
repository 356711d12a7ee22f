// The VSL integral (shaders/shared/vsl.h): the Monte Carlo estimator against
// the deterministic quadrature (host/quadrature.cpp), the analytic sphere
// light, the far-field VPL limit, and behaviour inside and at the sphere.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "host/quadrature.h"
#include "shared/vsl.h"
#include "vsl_cases.h"

using namespace vsl;
using namespace vsl::test;
using shader::Receiver;
using shader::VslLight;

namespace {

struct Estimate {
  glm::dvec3 mean{0.0}, stderr_{0.0};
};

// Mean and standard error over `streams` independent sequences.
Estimate estimate(const Receiver& r, const VslLight& L, int streams, float multiplier = 1.0f) {
  glm::vec3 axis;
  const float sin2 = shader::vsl_cone(r, L, axis);
  const uint32_t m = shader::vsl_sample_count(r, L, sin2, multiplier);
  glm::dvec3 s(0.0), s2(0.0);
  for (int k = 0; k < streams; ++k) {
    const glm::dvec3 v(shader::vsl_contribution(r, L, m, shader::hash_u32(uint32_t(k) * 7919u + 17u)));
    s += v;
    s2 += v * v;
  }
  Estimate e;
  e.mean = s / double(streams);
  const glm::dvec3 var = glm::max(s2 / double(streams) - e.mean * e.mean, glm::dvec3(0.0));
  e.stderr_ = glm::sqrt(var / double(streams));
  return e;
}

struct Case {
  std::string name;
  Receiver r;
  VslLight L;
};

std::vector<Case> grid() {
  std::vector<Case> cases;
  const Material* mats[] = {&kDiffuse, &kPlastic, &kGlossy, &kAniso};
  const float ratios[] = {0.5f, 1.5f, 4.0f, 30.0f};  // d / r: inside, near, mid, far
  for (const Material* mx : mats)
    for (const Material* mp : mats)
      for (float q : ratios) {
        // Head-on: the light straight above, seen from a view that puts it
        // near the receiver's mirror direction, lit from near its own mirror.
        const glm::vec3 dir = unit(0.2f, 0.1f, 1.0f);
        cases.push_back({std::string(mx->name) + "_" + mp->name + "_q" + std::to_string(q),
                         receiver(*mx, unit(-0.3f, -0.1f, 1.0f)),
                         surface_light(*mp, dir, 1.0f, 1.0f / q, unit(0.4f, 0.3f, -1.0f))});
      }
  // Grazing: the light low over the horizon, and a grazing view.
  for (const Material* m : mats) {
    cases.push_back({std::string("grazing_light_") + m->name, receiver(*m, unit(-1.0f, 0.0f, 0.4f)),
                     surface_light(*m, unit(1.0f, 0.0f, 0.18f), 1.0f, 0.3f, unit(0.0f, 0.5f, 1.0f))});
    cases.push_back({std::string("grazing_view_") + m->name, receiver(*m, unit(-1.0f, 0.0f, 0.05f)),
                     surface_light(*m, unit(0.5f, 0.0f, 1.0f), 1.0f, 0.4f, unit(-0.2f, 0.0f, -1.0f))});
  }
  return cases;
}

}  // namespace

// The estimator is unbiased: its mean over independent sequences equals the
// quadrature within 3 standard errors (fixed seeds, so failures reproduce).
TEST(VslIntegral, EstimatorMatchesQuadrature) {
  int nonzero = 0;
  for (const Case& c : grid()) {
    const glm::dvec3 q = vsl_quadrature(c.r, c.L, 1e-5);
    const Estimate e = estimate(c.r, c.L, 400);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_TRUE(std::isfinite(e.mean[ch])) << c.name;
      EXPECT_LE(std::abs(e.mean[ch] - q[ch]), 3.0 * e.stderr_[ch] + 1e-6 * std::abs(q[ch]) + 1e-12)
          << c.name << " channel " << ch << ": estimate " << e.mean[ch] << " +- " << e.stderr_[ch]
          << ", quadrature " << q[ch];
    }
    if (q.x > 0.0) ++nonzero;
  }
  EXPECT_GT(nonzero, 60);  // the grid is not vacuous
}

// The emitters' own kinds (bounce-0 lights): an area emitter's point, which
// the estimator evaluates and samples as a white Lambert surface light, and
// point and spot lights, whose lobes it does not sample, against the
// quadrature of light_integrand (emission_lobe's per-kind code). Facing
// pairs only: the quadrature has no facing early-out.
TEST(VslIntegral, EmitterKindsMatchQuadrature) {
  const Material* mats[] = {&kDiffuse, &kPlastic, &kGlossy, &kAniso};
  const float ratios[] = {0.5f, 1.5f, 4.0f, 30.0f};
  const int kinds[] = {VL_AREA, VL_POINT, VL_SPOT};
  int nonzero = 0;
  for (int kind : kinds)
    for (const Material* m : mats)
      for (float q : ratios) {
        const Receiver r = receiver(*m, unit(-0.3f, -0.1f, 1.0f));
        const glm::vec3 dir = unit(0.2f, 0.1f, 1.0f);
        VslLight L{};
        // Facing the receiver, tilted so the lobe is not symmetric about the cone.
        const glm::vec3 n = glm::normalize(-dir + glm::vec3(0.3f, 0.0f, 0.0f));
        L.p_radius = glm::vec4(dir, 1.0f / q);
        L.n_kind = glm::vec4(n, float(kind));
        L.phi = glm::vec4(1.0f, 0.7f, 0.4f, 0.0f);
        L.extra = glm::vec4(1.5f, 1.0f, 0.0f, 0.0f);  // bounce 0
        if (kind == VL_SPOT) L.base = glm::vec4(0.95f, 0.8f, 0.0f, 0.0f);  // cos inner, cos outer
        const std::string name = std::to_string(kind) + "_" + m->name + "_q" + std::to_string(q);
        const glm::dvec3 quad = vsl_quadrature(r, L, 1e-5);
        const Estimate e = estimate(r, L, 400);
        for (int ch = 0; ch < 3; ++ch)
          EXPECT_LE(std::abs(e.mean[ch] - quad[ch]), 3.0 * e.stderr_[ch] + 1e-6 * std::abs(quad[ch]) + 1e-12)
              << name << " channel " << ch << ": estimate " << e.mean[ch] << " +- " << e.stderr_[ch]
              << ", quadrature " << quad[ch];
        if (quad.x > 0.0) ++nonzero;
      }
  EXPECT_GT(nonzero, 40);
}

// A directional light is the VPL's parallel light, whatever the estimator.
TEST(VslIntegral, DirectionalIsTheVpl) {
  for (const Material* m : {&kDiffuse, &kGlossy, &kAniso}) {
    const Receiver r = receiver(*m, unit(-0.3f, -0.1f, 1.0f));
    VslLight L{};
    L.n_kind = glm::vec4(-unit(0.4f, 0.2f, 1.0f), float(VL_DIRECTIONAL));
    L.phi = glm::vec4(2.0f, 1.0f, 0.5f, 0.0f);
    L.extra = glm::vec4(1.5f, 1.0f, 0.0f, 3.0f);
    const glm::vec3 v = shader::vsl_contribution(r, L, 4u, 7u);
    const glm::vec3 p = shader::vpl_contribution(r, L, false, 0.0f);
    EXPECT_GT(p.x, 0.0f) << m->name;
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(v[ch], p[ch], 1e-6f * p[ch]) << m->name;
  }
}

// vsl_direction is the three samplers in one: strategy 0 is cone_sample,
// 1 the receiver's brdf_sample and 2 the light's, reversed, each kept only
// inside the cone. Rounding may move a sample across the cone's rim or a
// horizon in one and not the other: at most 1 in 1,000.
TEST(VslIntegral, OneSamplerIsTheThreeSamplers) {
  vsl::Pcg32 rng(5);
  int kept = 0, disagree = 0, total = 0;
  for (const Material* m : {&kDiffuse, &kPlastic, &kGlossy, &kAniso})
    for (double s2 : {0.9, 0.2, 1e-3, 1e-6}) {
      const Receiver r = receiver(*m, unit(-0.3f, -0.1f, 1.0f));
      const VslLight L = surface_light(*m, unit(0.3f, 0.1f, 1.0f), 1.0f, 0.5f, unit(-0.2f, 0.3f, -1.0f));
      const shader::LightEval e = shader::light_eval(L);
      // The receiver's mirror direction: BRDF samples land in the cone.
      const glm::vec3 axis = glm::normalize(2.0f * glm::dot(r.w_o, r.frame.n) * r.frame.n - r.w_o);
      const float sin2 = float(s2);
      const float ps = shader::specular_probability(r.brdf, glm::dot(r.frame.n, r.w_o));
      for (int k = 0; k < 3000; ++k) {
        const glm::vec3 u(rng.uniform(), rng.uniform(), rng.uniform());
        for (int strategy = 0; strategy < 3; ++strategy) {
          glm::vec3 w, ref;
          const bool ok = shader::vsl_direction(shader::lobe_sampler(r.brdf, r.frame, r.w_o, ps),
                                                shader::lobe_sampler(e.brdf, e.frame, e.w_in, e.spec_prob), axis,
                                                sin2, strategy, u, w);
          bool ref_ok = true;
          if (strategy == 0) {
            ref = shader::cone_sample(axis, sin2, glm::vec2(u));
          } else if (strategy == 1) {
            ref_ok = shader::brdf_sample(r.brdf, r.frame, r.w_o, u, ref) && shader::cone_contains(axis, sin2, ref);
          } else {
            ref_ok = shader::brdf_sample(e.brdf, e.frame, e.w_in, u, ref);
            ref = -ref;
            ref_ok = ref_ok && shader::cone_contains(axis, sin2, ref);
          }
          ++total;
          if (ok != ref_ok) {
            ++disagree;
          } else if (ok) {
            ++kept;
            EXPECT_LT(glm::length(w - ref), 2e-5f) << m->name << " sin2 " << s2 << " strategy " << strategy;
          }
          if (strategy == 0) {
            EXPECT_TRUE(ok && shader::cone_contains(axis, sin2, w));
          }
        }
      }
    }
  EXPECT_LE(disagree, total / 1000) << kept << " kept of " << total;
  EXPECT_GT(kept, total / 3);
}

// Constant integrands: the cone integral of cos_x is the irradiance of a
// uniform sphere light fully above the horizon, E = pi sin^2(a) cos(theta).
TEST(VslIntegral, QuadratureReproducesSphereIrradiance) {
  const double sin2s[] = {0.9, 0.5, 0.1, 1e-3, 1e-6};
  const double thetas[] = {0.0, 0.3, 0.6};
  for (double s2 : sin2s)
    for (double th : thetas) {
      const double a = std::asin(std::sqrt(s2));
      if (th + a >= M_PI / 2) continue;  // must stay above the horizon
      const glm::dvec3 axis(std::sin(th), 0.0, std::cos(th));
      const double e = cone_quadrature(axis, s2, [](const glm::dvec3& w) { return std::max(w.z, 0.0); }, 1.0, 1e-9);
      EXPECT_NEAR(e / (M_PI * s2 * std::cos(th)), 1.0, 1e-7) << "sin2 " << s2 << " theta " << th;
    }
}

// The same with the estimator: Lambert receiver (f = 1/pi) and a light
// whose lobe is isotropic, so F = cos_x / (4 pi^2) is known in closed form.
TEST(VslIntegral, EstimatorReproducesSphereIrradiance) {
  const Receiver r = receiver(kDiffuse, unit(0, 0, 1), glm::vec3(1.0f));
  Receiver lam = r;
  lam.brdf = shader::make_brdf_params(glm::vec3(1.0f), 0.0f, 1.0f, 0.0f, 1.5f, 0.0f, glm::vec3(1.0f));  // no specular
  const double sin2s[] = {0.8, 0.3, 0.05, 1e-3};
  for (double s2 : sin2s) {
    VslLight L{};
    const double d = 1.0, radius = std::sqrt(s2) * d;
    const glm::vec3 dir = unit(0.3f, 0.0f, 1.0f);
    L.p_radius = glm::vec4(dir * float(d), float(radius));
    L.n_kind = glm::vec4(-dir, float(VL_POINT));
    L.phi = glm::vec4(1.0f);
    const Estimate e = estimate(lam, L, 400);
    // Phi/(pi r^2) * (1/pi) * (1/(4 pi)) * pi sin^2(a) cos(theta).
    const double cos_t = dir.z;
    const double expect = 1.0 / (M_PI * radius * radius) / M_PI / (4.0 * M_PI) * M_PI * s2 * cos_t;
    EXPECT_NEAR(e.mean.x, expect, 3.0 * e.stderr_.x + 1e-6 * expect) << "sin2 " << s2;
  }
}

// Far field: for d/r >= 1e3 the VSL is the VPL within 1e-3.
TEST(VslIntegral, FarFieldIsTheVpl) {
  const float ratios[] = {1e3f, 3e3f, 1e4f, 1e6f};
  for (const Material* m : {&kDiffuse, &kPlastic, &kGlossy, &kAniso})
    for (float q : ratios) {
      const Receiver r = receiver(*m, unit(-0.3f, -0.1f, 1.0f));
      const VslLight L = surface_light(*m, unit(0.2f, 0.1f, 1.0f), 2.0f, 2.0f / q, unit(0.4f, 0.3f, -1.0f));
      const glm::vec3 vsl = shader::vsl_contribution(r, L, 1u, 5u);
      const glm::vec3 vpl = shader::vpl_contribution(r, L, false, 0.0f);
      for (int c = 0; c < 3; ++c) {
        ASSERT_GT(vpl[c], 0.0f);
        EXPECT_NEAR(vsl[c] / vpl[c], 1.0f, 1e-3f) << m->name << " d/r " << q;
      }
    }
}

// Inside the sphere and at its surface: finite, non-negative, and
// continuous across d = r (same sequence on both sides).
TEST(VslIntegral, InsideAndAtTheBoundary) {
  const double ratios[] = {0.0, 1e-6, 0.5, 1.0 - 1e-6, 1.0, 1.0 + 1e-6, 2.0};
  for (const Material* m : {&kDiffuse, &kGlossy, &kAniso}) {
    std::vector<glm::vec3> at;
    for (double q : ratios) {
      const Receiver r = receiver(*m, unit(-0.3f, -0.1f, 1.0f));
      const float radius = 0.5f;
      const VslLight L = surface_light(*m, unit(0.2f, 0.1f, 1.0f), float(q * radius), radius,
                                       unit(0.4f, 0.3f, -1.0f));
      const glm::vec3 v = shader::vsl_contribution(r, L, 16u, 99u);
      for (int c = 0; c < 3; ++c) {
        EXPECT_TRUE(std::isfinite(v[c])) << m->name << " d/r " << q;
        EXPECT_GE(v[c], 0.0f) << m->name << " d/r " << q;
      }
      at.push_back(v);
    }
    // Indices 3, 4, 5 straddle d = r.
    for (int i : {3, 5})
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(at[i][c], at[4][c], 1e-3f * std::max(at[4][c], 1e-6f)) << m->name;
    EXPECT_GT(at[4].x, 0.0f) << m->name;
  }
}

// No NaN or Inf anywhere: roughness 0..1, anisotropy -1..1, grazing
// directions, zero-power lights and r = 0.
TEST(VslIntegral, RobustAtTheExtremes) {
  const float roughs[] = {0.0f, 1e-4f, 0.02f, 0.5f, 1.0f};
  const float anisos[] = {-1.0f, 0.0f, 1.0f};
  const float radii[] = {0.0f, 1e-6f, 0.1f, 10.0f};
  const glm::vec3 views[] = {unit(0, 0, 1), unit(1, 0, 1e-6f), unit(0.3f, 0.2f, -0.5f)};
  int n = 0;
  for (float ro : roughs)
    for (float an : anisos)
      for (float rad : radii)
        for (glm::vec3 v : views)
          for (float power : {0.0f, 1.0f}) {
            const Material m{"x", 0.5f, ro, an};
            Receiver r = receiver(m, v);
            VslLight L = surface_light(m, unit(1.0f, 0.0f, 1e-4f), 1.0f, rad, unit(0.0f, 0.0f, -1.0f));
            L.phi = glm::vec4(glm::vec3(power), ro);
            const glm::vec3 a = shader::vsl_contribution(r, L, 8u, 3u);
            const glm::vec3 b = shader::vpl_contribution(r, L, true, 10.0f);
            for (int c = 0; c < 3; ++c) {
              ASSERT_TRUE(std::isfinite(a[c]) && a[c] >= 0.0f) << ro << " " << an << " " << rad;
              ASSERT_TRUE(std::isfinite(b[c]) && b[c] >= 0.0f) << ro << " " << an << " " << rad;
            }
            ++n;
          }
  EXPECT_EQ(n, 5 * 3 * 4 * 3 * 2);
}

// Clamping only removes energy, and keeps the hue.
TEST(VplContribution, ClampScalesDown) {
  const Receiver r = receiver(kGlossy, unit(-0.3f, -0.1f, 1.0f));
  const VslLight L = surface_light(kGlossy, unit(0.2f, 0.1f, 1.0f), 0.05f, 0.0f, unit(0.4f, 0.3f, -1.0f));
  const glm::vec3 full = shader::vpl_contribution(r, L, false, 0.0f);
  const glm::vec3 clamped = shader::vpl_contribution(r, L, false, 0.01f);
  ASSERT_GT(full.x, 0.01f);
  EXPECT_NEAR(std::max({clamped.x, clamped.y, clamped.z}), 0.01f, 1e-7f);
  for (int c = 0; c < 3; ++c) EXPECT_LE(clamped[c], full[c]);
  EXPECT_NEAR(clamped.y / clamped.x, full.y / full.x, 1e-5f);
}

// Issue 12, finding 5: a glossy dielectric's highlight inside a cone much
// wider than it. A glTF plastic (F0 = 0.04) at roughness 0.1 picks its
// specular lobe for only a few percent of BRDF samples, and the sample count
// used to size the lobe as the hemisphere for such surfaces: one cone sample
// per pixel, which found the 1e-3 sr highlight rarely (speckle). Sized from
// the lobe itself, the count grows and the noise falls; both stay unbiased.
TEST(VslIntegral, GlossyDielectricHighlightIsSampled) {
  const Material plastic{"plastic_0.1", 0.0f, 0.1f, 0.0f};
  // The light in the receiver's mirror direction, 1 m away, radius 0.15 m
  // (a cone of 0.07 sr), itself diffuse.
  const glm::vec3 w_o = unit(-0.5f, 0.0f, 1.0f);
  const glm::vec3 mirror = unit(0.5f, 0.0f, 1.0f);
  const Receiver r = receiver(plastic, w_o, glm::vec3(0.8f));
  const VslLight L = surface_light(kDiffuse, mirror, 1.0f, 0.15f, unit(0.3f, 0.2f, -1.0f));
  glm::vec3 axis;
  const float sin2 = shader::vsl_cone(r, L, axis);
  const uint32_t m = shader::vsl_sample_count(r, L, sin2, 1.0f);
  EXPECT_GT(m, 4u) << "a cone ~70x wider than the highlight gets several samples";

  const glm::dvec3 q = vsl_quadrature(r, L, 1e-7);
  auto stats = [&](uint32_t samples, double& mean, double& rel_std) {
    const int n = 4000;
    double s = 0.0, s2 = 0.0;
    for (int k = 0; k < n; ++k) {
      const double v = shader::vsl_contribution(r, L, samples, shader::hash_u32(uint32_t(k) * 7919u + 3u)).x;
      s += v;
      s2 += v * v;
    }
    mean = s / n;
    rel_std = std::sqrt(std::max(s2 / n - mean * mean, 0.0)) / mean;
    EXPECT_NEAR(mean, q.x, 4.0 * rel_std * mean / std::sqrt(double(n))) << samples << " samples: biased";
  };
  double mean1, rel1, mean_m, rel_m;
  stats(1u, mean1, rel1);
  stats(m, mean_m, rel_m);
  std::printf("plastic highlight in a 0.07 sr cone: 1 sample rel. std %.3f (the old count), %u samples %.3f\n", rel1,
              m, rel_m);
  EXPECT_LT(rel_m, 0.5 * rel1);
  EXPECT_LT(rel_m, 0.5);  // measured 0.42 with 16 samples, 2.04 with the old single one
}
