// The shared BRDF (shaders/shared/brdf.h), compiled as C++: analytic values,
// normalisation of the GGX distribution, reciprocity and energy bounds.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "shared/brdf.h"

using namespace vsl::shader;

namespace {

Frame z_frame() { return make_frame(vec3(0, 0, 1), vec3(1, 0, 0), 1.0f, 0.0f); }

vec3 sphere_dir(float u, float v) {  // uniform on the sphere
  float z = 1.0f - 2.0f * u;
  float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
  float phi = 2.0f * float(VSL_PI) * v;
  return vec3(r * std::cos(phi), r * std::sin(phi), z);
}

}  // namespace

TEST(Brdf, SpecularZeroIsLambert) {
  BrdfParams p = make_brdf_params(vec3(0.5f, 0.25f, 1.0f), 0.0f, 0.7f, 0.0f, 1.5f, 0.0f, vec3(1.0f));
  vec3 wo = normalize(vec3(0.3f, -0.2f, 0.9f));
  vec3 wi = normalize(vec3(-0.5f, 0.1f, 0.6f));
  vec3 f = brdf_eval(p, z_frame(), wo, wi);
  EXPECT_NEAR(f.x, 0.5f / VSL_PI, 1e-6);
  EXPECT_NEAR(f.y, 0.25f / VSL_PI, 1e-6);
  EXPECT_NEAR(f.z, 1.0f / VSL_PI, 1e-6);
}

TEST(Brdf, ZeroBelowHorizon) {
  BrdfParams p = make_brdf_params(vec3(0.8f), 0.5f, 0.3f, 0.0f, 1.5f, 1.0f, vec3(1.0f));
  vec3 f = brdf_eval(p, z_frame(), normalize(vec3(0.2f, 0, 1)), normalize(vec3(0.2f, 0, -1)));
  EXPECT_EQ(f.x, 0.0f);
}

// Integral of D(h) (n.h) over the hemisphere is 1 for every alpha, isotropic
// or not (the defining normalisation of a microfacet distribution).
TEST(Brdf, GgxDistributionIsNormalised) {
  const float alphas[][2] = {{1.0f, 1.0f}, {0.5f, 0.5f}, {0.2f, 0.2f}, {0.6f, 0.15f}};
  for (const auto& a : alphas) {
    // Midpoint rule over (cos theta, phi) with cos-theta cells packed toward
    // the pole, where the narrow lobes live.
    const int nt = 4000, np = 256;
    double sum = 0.0;
    for (int i = 0; i < nt; ++i) {
      const double s0 = double(i) / nt, s1 = double(i + 1) / nt;
      const double c0 = 1.0 - s0 * s0 * s0, c1 = 1.0 - s1 * s1 * s1;  // cos theta
      const double cm = 0.5 * (c0 + c1), dc = c0 - c1;
      const double sm = std::sqrt(std::max(0.0, 1.0 - cm * cm));
      for (int j = 0; j < np; ++j) {
        const double phi = 2.0 * VSL_PI * (j + 0.5) / np;
        const float th = float(sm * std::cos(phi)), bh = float(sm * std::sin(phi));
        sum += ggx_d(th, bh, float(cm), a[0], a[1]) * cm * dc * (2.0 * VSL_PI / np);
      }
    }
    EXPECT_NEAR(sum, 1.0, 2e-3) << "alpha " << a[0] << "," << a[1];
  }
}

// docs/method.md section 9: the textbook denominator is 0 at alpha=1e-4, n.h=1 in
// float32. The form used here stays finite.
TEST(Brdf, NarrowLobeStaysFinite) {
  const float d = ggx_d(0.0f, 0.0f, 1.0f, 1e-4f, 1e-4f);
  EXPECT_TRUE(std::isfinite(d));
  EXPECT_NEAR(d * (VSL_PI * 1e-8), 1.0, 1e-4);
  BrdfParams p = make_brdf_params(vec3(1.0f), 1.0f, 0.0f, 0.0f, 1.5f, 1.0f, vec3(1.0f));
  vec3 w = normalize(vec3(0.3f, 0.0f, 1.0f));
  vec3 mirror = vec3(-w.x, -w.y, w.z);
  vec3 f = brdf_eval(p, z_frame(), w, mirror);
  EXPECT_TRUE(std::isfinite(f.x) && f.x > 0.0f);
}

TEST(Brdf, Reciprocity) {
  vsl::Pcg32 rng(7);
  for (int k = 0; k < 200; ++k) {
    BrdfParams p = make_brdf_params(vec3(rng.uniform(), rng.uniform(), rng.uniform()), rng.uniform(),
                                    0.05f + rng.uniform(), rng.uniform(), 1.2f + rng.uniform(),
                                    rng.uniform(), vec3(1.0f));
    Frame f = make_frame(vec3(0, 0, 1), vec3(1, 0, 0), 1.0f, 6.28f * rng.uniform());
    vec3 a = sphere_dir(rng.uniform() * 0.5f, rng.uniform());
    vec3 b = sphere_dir(rng.uniform() * 0.5f, rng.uniform());
    vec3 fab = brdf_eval(p, f, a, b), fba = brdf_eval(p, f, b, a);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fab[c], fba[c], 1e-4f * std::max(1.0f, fab[c]));
  }
}

// White furnace: a white material reflects at most what arrives. Estimated by
// uniform hemisphere sampling; the bound allows 4 standard errors.
TEST(Brdf, WhiteFurnaceEnergyBound) {
  const float roughness[] = {1.0f, 0.5f, 0.25f};
  const float metallic[] = {0.0f, 1.0f};
  for (float r : roughness)
    for (float m : metallic) {
      BrdfParams p = make_brdf_params(vec3(1.0f), m, r, 0.0f, 1.5f, 1.0f, vec3(1.0f));
      vec3 wo = normalize(vec3(0.5f, 0.0f, 0.8f));
      vsl::Pcg32 rng(11);
      const int n = 200000;
      double sum = 0.0, sum2 = 0.0;
      for (int i = 0; i < n; ++i) {
        vec3 wi = sphere_dir(rng.uniform() * 0.5f, rng.uniform());  // upper hemisphere
        double v = brdf_eval(p, z_frame(), wo, wi).x * wi.z * 2.0 * VSL_PI;
        sum += v;
        sum2 += v * v;
      }
      const double mean = sum / n;
      const double se = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      EXPECT_LE(mean, 1.0 + 4.0 * se) << "roughness " << r << " metallic " << m;
      // Single-scattering GGX loses up to ~60% at alpha = 1 (Kulla and Conty
      // 2017), so only a loose floor: the lobe is not black.
      EXPECT_GT(mean, 0.25) << "roughness " << r << " metallic " << m;
    }
}

TEST(Brdf, FrameIsOrthonormal) {
  Frame f = make_frame(normalize(vec3(0.2f, 0.3f, 0.9f)), vec3(1, 0, 0), -1.0f, 0.7f);
  EXPECT_NEAR(dot(f.t, f.n), 0.0f, 1e-6f);
  EXPECT_NEAR(dot(f.b, f.n), 0.0f, 1e-6f);
  EXPECT_NEAR(length(f.t), 1.0f, 1e-6f);
  // A tangent parallel to n still gives a valid frame.
  Frame g = make_frame(vec3(0, 0, 1), vec3(0, 0, 1), 1.0f, 0.0f);
  EXPECT_NEAR(length(g.t), 1.0f, 1e-6f);
  EXPECT_NEAR(dot(g.t, g.n), 0.0f, 1e-6f);
}
