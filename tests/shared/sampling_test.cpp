// The samplers of the shared shader headers, compiled as C++: chi-square
// goodness of fit of brdf_sample against brdf_pdf and of cone_sample against
// cone_pdf, normalisation of the pdfs, the white furnace, and finiteness at
// the parameter and angle extremes. (Analytic BRDF values, reciprocity and
// the normalisation of D live in tests/render/brdf_test.cpp.)
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/random.h"
#include "shared/brdf.h"
#include "shared/chi2.h"
#include "shared/cone.h"

using namespace vsl::shader;
using vsl::Pcg32;
using vsl::test::Chi2Options;
using vsl::test::Chi2Result;
using vsl::test::DirectionChart;

namespace {

constexpr double kPi = 3.14159265358979323846;
// Samples per chi-square case; VSL_CHI2_SAMPLES overrides it for deeper runs.
const std::int64_t kSamples = [] {
  const char* e = std::getenv("VSL_CHI2_SAMPLES");
  return e != nullptr && std::atoll(e) > 0 ? std::int64_t(std::atoll(e)) : std::int64_t(1000000);
}();

glm::dvec3 dv(vec3 v) { return glm::dvec3(v); }
vec3 fv(const glm::dvec3& v) { return vec3(v); }
bool finite3(vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// ---------------------------------------------------------------- BRDF cases

struct BrdfCase {
  float roughness;
  float anisotropy;
  float rotation;  // anisotropy direction, radians from the tangent
  float metallic;
  float theta_o_deg;

  std::string name() const {
    std::ostringstream s;
    s << "brdf r" << roughness << " aniso" << anisotropy << "@" << rotation << " metal" << metallic
      << " theta_o" << theta_o_deg;
    return s.str();
  }
};

// A tilted shading normal, so that the frame construction is exercised too.
const vec3 kNormal = normalize(vec3(0.21f, -0.33f, 0.92f));
const vec3 kTangent = vec3(1.0f, 0.0f, 0.0f);

struct BrdfSetup {
  BrdfParams p;
  Frame f;
  vec3 w_o;
};

// w_o at theta_o from n, at azimuth 0.35 rad from the (unrotated) tangent.
vec3 view_dir(float theta_o_deg) {
  const Frame f0 = make_frame(kNormal, kTangent, 1.0f, 0.0f);
  const double th = theta_o_deg * kPi / 180.0, ph = 0.35;
  return normalize(fv(std::sin(th) * (std::cos(ph) * dv(f0.t) + std::sin(ph) * dv(f0.b)) +
                      std::cos(th) * dv(f0.n)));
}

BrdfSetup setup(const BrdfCase& c, vec3 base = vec3(0.9f, 0.6f, 0.3f), float specular = 1.0f) {
  BrdfSetup s;
  s.p = make_brdf_params(base, c.metallic, c.roughness, c.anisotropy, 1.5f, specular, vec3(1.0f));
  s.f = make_frame(kNormal, kTangent, 1.0f, c.rotation);
  s.w_o = view_dir(c.theta_o_deg);
  return s;
}

std::vector<BrdfCase> brdf_cases() {
  std::vector<BrdfCase> v;
  const float rough[] = {1.0f, 0.6f, 0.3f, 0.1f};
  const float aniso[][2] = {{0.0f, 0.0f}, {0.5f, 0.6f}, {0.9f, 2.1f}};
  const float metal[] = {0.0f, 1.0f};
  const float theta[] = {0.0f, 60.0f, 85.0f};
  for (float r : rough)
    for (const auto& a : aniso)
      for (float m : metal)
        for (float t : theta) v.push_back({r, a[0], a[1], m, t});
  return v;
}

const double kConeSin2[] = {1.0, 0.5, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10};
// float32 axes (unit to float precision), so that the charts in double use
// exactly the axis the sampler gets. (Not dvec3 constants converted to vec3
// and back: GCC 12.2 at -O2 lets the SLP vectorizer drop the float rounding
// of such a round trip for two of the three components.)
const vec3 kConeAxes[] = {vec3(0.0f, 0.0f, 1.0f), vec3(0.48f, -0.6f, 0.64f)};

// The chi-square cases of cone_sample: every sin^2 a about +z, whose float32
// directions resolve any cone; about an oblique axis down to 1e-8 only. There
// float32 unit vectors are spaced ~3e-8 to 6e-8 apart, so a cone of radius
// 1.4e-5 (sin^2 a = 1e-10) holds only a few 1e5 representable directions and
// its samples land on that lattice (chi-square p ~ 1e-9 with 1e6 samples): a
// limit of float32, not of the sampler (containment is still checked there).
std::vector<std::pair<vec3, double>> cone_cases() {
  std::vector<std::pair<vec3, double>> v;
  for (const vec3& axis : kConeAxes)
    for (double s2 : kConeSin2)
      if (axis.z == 1.0f || s2 >= 1e-8) v.emplace_back(axis, s2);
  return v;
}

// Every chi-square test of this file, for the Bonferroni correction.
const int kNumChi2Tests = int(brdf_cases().size() + cone_cases().size());

// Double-precision references of Heitz (2018): the distribution of visible
// normals D_v(h) = G1(w_o) max(0, w_o.h) D(h) / n.w_o, and the density of its
// reflections D_v(h) / (4 w_o.h) = G1(w_o) D(h) / (4 n.w_o) at w_i anywhere
// on the sphere (the part below the horizon is what brdf_sample rejects).
struct Ggx {
  glm::dvec3 t, b, n, wo;
  double at, ab, g1;

  explicit Ggx(const BrdfSetup& s)
      : t(dv(s.f.t)), b(dv(s.f.b)), n(dv(s.f.n)), wo(dv(s.w_o)), at(s.p.alpha_t), ab(s.p.alpha_b) {
    const double vx = glm::dot(t, wo) * at, vy = glm::dot(b, wo) * ab, vz = glm::dot(n, wo);
    const double lambda = 0.5 * (std::sqrt(1.0 + (vx * vx + vy * vy) / (vz * vz)) - 1.0);
    g1 = 1.0 / (1.0 + lambda);
  }
  double d(const glm::dvec3& h) const {
    const double hz = glm::dot(n, h);
    if (hz <= 0.0) return 0.0;
    const double x = glm::dot(t, h) / at, y = glm::dot(b, h) / ab;
    const double q = x * x + y * y + hz * hz;
    return 1.0 / (kPi * at * ab * q * q);
  }
  double visible(const glm::dvec3& h) const {
    return g1 * std::max(0.0, glm::dot(wo, h)) * d(h) / glm::dot(n, wo);
  }
  double reflected(const glm::dvec3& wi) const {
    const glm::dvec3 h = wo + wi;
    const double hl = glm::length(h);
    return hl < 1e-300 ? 0.0 : g1 * d(h / hl) / (4.0 * glm::dot(n, wo));
  }
};

}  // namespace

// ------------------------------------------------------- the test harness

TEST(Chi2, IncompleteGammaKnownValues) {
  using vsl::test::gamma_p;
  using vsl::test::gamma_q;
  for (double x : {1e-6, 0.1, 0.5, 1.0, 2.0, 5.0, 20.0, 80.0}) {
    EXPECT_NEAR(gamma_q(1.0, x), std::exp(-x), 1e-14 + 1e-12 * std::exp(-x)) << x;
    EXPECT_NEAR(gamma_q(0.5, x), std::erfc(std::sqrt(x)), 1e-14 + 1e-11 * std::erfc(std::sqrt(x))) << x;
    EXPECT_NEAR(gamma_p(3.0, x), 1.0 - std::exp(-x) * (1.0 + x + 0.5 * x * x), 1e-13) << x;
  }
  // Both regimes agree across the switch at x = a + 1, and P + Q = 1.
  for (double a : {0.5, 3.0, 50.0, 399.5, 4000.0})
    for (double x : {0.5 * a, a + 1.0 - 1e-9, a + 1.0 + 1e-9, 2.0 * a}) {
      EXPECT_NEAR(gamma_p(a, x) + gamma_q(a, x), 1.0, 1e-12) << a << " " << x;
    }
  EXPECT_NEAR(gamma_p(50.0, 51.0 - 1e-9), gamma_p(50.0, 51.0 + 1e-9), 1e-9);
  // The chi-square median is close to dof (1 - 2/(9 dof))^3.
  for (double k : {10.0, 100.0, 799.0}) {
    const double median = k * std::pow(1.0 - 2.0 / (9.0 * k), 3.0);
    EXPECT_NEAR(vsl::test::chi2_p_value(median, k), 0.5, 2e-3) << k;
  }
  EXPECT_NEAR(vsl::test::chi2_p_value(6.63489660102, 1.0), 0.01, 1e-9);   // 99% quantile, 1 dof
  EXPECT_NEAR(vsl::test::chi2_p_value(23.2092511589, 10.0), 0.01, 1e-9);  // 99% quantile, 10 dof
}

namespace {

// Cosine-weighted hemisphere about +z, exact density cos / pi.
bool cosine_sampler(Pcg32& rng, glm::dvec3& w) {
  const double u = rng.uniform(), v = rng.uniform();
  const double r = std::sqrt(u), phi = 2.0 * kPi * v;
  w = glm::dvec3(r * std::cos(phi), r * std::sin(phi), std::sqrt(1.0 - u));
  return true;
}

Chi2Options quiet() {
  Chi2Options o;
  o.dump_on_failure = false;
  return o;
}

}  // namespace

TEST(Chi2, AcceptsAnExactSampler) {
  DirectionChart chart(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), 1.0);
  auto pdf = [](const glm::dvec3& w) { return std::max(w.z, 0.0) / kPi; };
  Chi2Result r = vsl::test::chi2_direction_test("cosine", chart, cosine_sampler, pdf, 200000, 3, quiet());
  EXPECT_TRUE(r.passed) << r.message;
  EXPECT_NEAR(r.integral, 1.0, 1e-9);
  EXPECT_EQ(r.dof, 799);
}

// The harness has power: it rejects a sampler whose pdf is off by a little.
TEST(Chi2, RejectsSlightlyWrongPdfs) {
  // Cosine samples against the uniform hemisphere: grossly wrong.
  DirectionChart chart(glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), 1.0);
  auto uniform = [](const glm::dvec3& w) { return w.z > 0.0 ? 0.5 / kPi : 0.0; };
  Chi2Result r = vsl::test::chi2_direction_test("cos-vs-uniform", chart, cosine_sampler, uniform, 100000, 3, quiet());
  EXPECT_FALSE(r.passed) << r.message;
  // GGX visible normals for roughness sqrt(0.3), tested against alpha 0.31.
  const vec3 wo = normalize(vec3(0.5f, 0.1f, 0.8f));
  const Frame f = make_frame(vec3(0, 0, 1), vec3(1, 0, 0), 1.0f, 0.0f);
  const BrdfParams ps = make_brdf_params(vec3(1.0f), 1.0f, std::sqrt(0.30f), 0.0f, 1.5f, 1.0f, vec3(1.0f));
  const BrdfParams pp = make_brdf_params(vec3(1.0f), 1.0f, std::sqrt(0.31f), 0.0f, 1.5f, 1.0f, vec3(1.0f));
  auto sampler = [&](Pcg32& rng, glm::dvec3& w) {
    vec3 wi;
    const bool ok = brdf_sample(ps, f, wo, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi);
    w = dv(wi);
    return ok;
  };
  auto pdf = [&](const glm::dvec3& w) { return double(brdf_pdf(pp, f, wo, fv(w))); };
  Chi2Options o = quiet();
  o.pilot_samples = 100000;
  r = vsl::test::chi2_direction_test("ggx-0.30-vs-0.31", chart, sampler, pdf, kSamples, 5, o);
  EXPECT_FALSE(r.passed) << r.message;
  // And the same sampler against its own pdf passes.
  auto own = [&](const glm::dvec3& w) { return double(brdf_pdf(ps, f, wo, fv(w))); };
  r = vsl::test::chi2_direction_test("ggx-0.30", chart, sampler, own, kSamples, 5, o);
  EXPECT_TRUE(r.passed) << r.message;
}

// ------------------------------------------------------------ brdf_sample

// brdf_sample draws from the density brdf_pdf: chi-square over the
// hemisphere about n (cells adapted to the lobe by an independent pilot
// run), with the samples rejected below the horizon as one more cell whose
// expectation is 1 - integral of brdf_pdf. Every accepted sample has pdf > 0.
TEST(Sampling, BrdfSampleMatchesPdfChi2) {
  const auto cases = brdf_cases();
  double weakest_p = 1.0;
  std::string weakest;
  for (size_t k = 0; k < cases.size(); ++k) {
    const BrdfCase& c = cases[k];
    const BrdfSetup s = setup(c);
    std::atomic<std::int64_t> zero_pdf{0}, bad{0};
    auto sampler = [&s, &zero_pdf, &bad](Pcg32& rng, glm::dvec3& w) {
      vec3 wi;
      const bool ok = brdf_sample(s.p, s.f, s.w_o, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi);
      if (!finite3(wi)) ++bad;
      if (ok) {
        const float pdf = brdf_pdf(s.p, s.f, s.w_o, wi);
        if (!(pdf > 0.0f) || !std::isfinite(pdf)) ++zero_pdf;
      }
      w = dv(wi);
      return ok;
    };
    auto pdf = [&s](const glm::dvec3& w) { return double(brdf_pdf(s.p, s.f, s.w_o, fv(w))); };
    DirectionChart chart(dv(s.f.n), dv(s.f.t), 1.0);
    Chi2Options o;
    o.pilot_samples = 100000;
    o.num_tests = kNumChi2Tests;
    const Chi2Result r = vsl::test::chi2_direction_test(c.name(), chart, sampler, pdf, kSamples, 1000 + k, o);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_EQ(zero_pdf.load(), 0) << c.name() << ": accepted samples with pdf <= 0 or non-finite";
    EXPECT_EQ(bad.load(), 0) << c.name() << ": non-finite w_i";
    if (r.p_value < weakest_p) {
      weakest_p = r.p_value;
      weakest = r.message;
    }
  }
  std::printf("[ weakest  ] %s\n", weakest.c_str());
}

namespace {

// Adaptive Gauss-Legendre (5 points against two halves) of f over [a, b].
template <class F>
double integrate_1d(const F& f, double a, double b, double tol, int depth = 0) {
  auto gl = [&](double x0, double x1) {
    static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                    0.9061798459386640};
    static constexpr double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                    0.4786286704993665, 0.2369268850561891};
    double sum = 0.0;
    for (int i = 0; i < 5; ++i) sum += w[i] * f(0.5 * (x0 + x1) + 0.5 * (x1 - x0) * x[i]);
    return 0.5 * (x1 - x0) * sum;
  };
  const double m = 0.5 * (a + b), whole = gl(a, b), parts = gl(a, m) + gl(m, b);
  if (depth >= 30 || std::abs(parts - whole) <= std::max(tol, 1e-9 * std::abs(parts))) return parts;
  return integrate_1d(f, a, m, 0.5 * tol, depth + 1) + integrate_1d(f, m, b, 0.5 * tol, depth + 1);
}

// Share of the visible normals whose reflection of w_o falls below the
// horizon (brdf_sample's rejections). With h at polar angle theta about n
// and azimuth phi, n.w_i = 2 (w_o.h)(n.h) - n.w_o = cos(theta_o) cos(2 theta)
// + sin(theta_o) cos(phi - phi_o) sin(2 theta): w_i is below the horizon
// exactly for theta >= pi/4 + delta/2, delta = atan2(sin(theta_o) cos(phi -
// phi_o), cos(theta_o)). So the boundary is analytic and the nested
// quadrature needs no discontinuous integrand.
double below_horizon_share(const Ggx& ggx, const DirectionChart& hemi) {
  const glm::dvec2 vo = hemi.coords(ggx.wo);  // (1 - cos theta_o, phi_o)
  const double cos_o = 1.0 - vo.x, sin_o = std::sqrt(std::max(0.0, vo.x * (2.0 - vo.x)));
  auto over_theta = [&](double phi) {
    const double delta = std::atan2(sin_o * std::cos(phi - vo.y), cos_o);
    const double u_star = std::max(1e-12, 1.0 - std::cos(0.25 * kPi + 0.5 * delta));  // 1 - cos(theta*)
    // d(omega) = du dphi for the chart with omc_max = 1. Panels geometric in
    // u, so that a lobe near u* (a sharp one at grazing w_o) is not stepped over.
    auto f = [&](double u) { return ggx.visible(hemi.direction(u, phi)); };
    const int panels = 12;
    double sum = 0.0;
    for (int k = 0; k < panels; ++k)
      sum += integrate_1d(f, u_star * std::pow(1.0 / u_star, double(k) / panels),
                          u_star * std::pow(1.0 / u_star, double(k + 1) / panels), 1e-9);
    return sum;
  };
  const int cells = 32;
  double sum = 0.0;
  for (int j = 0; j < cells; ++j)
    sum += integrate_1d(over_theta, 2.0 * kPi * j / cells, 2.0 * kPi * (j + 1) / cells, 1e-8);
  return sum;
}

}  // namespace

// Every lobe's pdf integrates to 1: the diffuse one over the hemisphere, the
// visible normals over the hemisphere of h (so their reflections over the
// sphere, the part below the horizon being the rejected samples). So the
// hemisphere integral of brdf_pdf plus the specular share of reflections
// below the horizon is 1. Deterministic quadrature, no samples; brdf_pdf is
// also compared pointwise with the double-precision reference.
TEST(Sampling, BrdfPdfIntegratesToOne) {
  double worst = 0.0, worst_vndf = 0.0, worst_rel = 0.0;
  std::string worst_case;
  for (const BrdfCase& c : brdf_cases()) {
    const BrdfSetup s = setup(c);
    const Ggx ggx(s);
    const glm::dvec3 n = dv(s.f.n);
    const double ps = specular_probability(s.p, dot(s.f.n, s.w_o));
    double max_rel = 0.0;
    auto pdf = [&](const glm::dvec3& w) {
      const double p = brdf_pdf(s.p, s.f, s.w_o, fv(w));
      const double nl = glm::dot(n, w);
      const double ref = (1.0 - ps) * nl / kPi + ps * ggx.reflected(w);
      if (nl > 1e-5 && ref > 1e-6) max_rel = std::max(max_rel, std::abs(p - ref) / ref);
      return p;
    };
    const DirectionChart hemi(n, dv(s.f.t), 1.0);
    const double i_pdf = vsl::test::integrate_region(hemi, pdf, 0.0, 1.0, 24, 24, 1e-6, 1e-4);
    const double i_vndf = vsl::test::integrate_region(hemi, [&](const glm::dvec3& h) { return ggx.visible(h); },
                                                      0.0, 1.0, 24, 24, 1e-6, 1e-4);
    const double p_below = below_horizon_share(ggx, hemi);
    const double total = i_pdf + ps * p_below;
    EXPECT_NEAR(i_vndf, 1.0, 1e-4) << c.name() << ": visible normals";
    EXPECT_NEAR(total, 1.0, 1e-3) << c.name() << ": hemisphere " << i_pdf << " + " << ps << " x below " << p_below;
    EXPECT_LT(max_rel, 1e-3) << c.name() << ": brdf_pdf vs double reference";
    if (std::abs(total - 1.0) > worst) {
      worst = std::abs(total - 1.0);
      worst_case = c.name();
    }
    worst_vndf = std::max(worst_vndf, std::abs(i_vndf - 1.0));
    worst_rel = std::max(worst_rel, max_rel);
  }
  std::printf("[ integral ] worst |1 - integral| %.3g (%s), visible normals %.3g, brdf_pdf vs reference %.3g\n",
              worst, worst_case.c_str(), worst_vndf, worst_rel);
}

namespace {

// Albedo integral of f cos over w_i for base colour 1 (red channel), by
// importance sampling with brdf_sample / brdf_pdf: mean and standard error.
std::pair<double, double> white_albedo(const BrdfCase& c, int n) {
  const BrdfSetup s = setup(c, vec3(1.0f));
  Pcg32 rng(77);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    vec3 wi;
    if (!brdf_sample(s.p, s.f, s.w_o, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi)) continue;
    const double v = brdf_eval(s.p, s.f, s.w_o, wi).x * dot(s.f.n, wi) / brdf_pdf(s.p, s.f, s.w_o, wi);
    if (!std::isfinite(v)) return {v, 0.0};
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n)};
}

}  // namespace

// White furnace: with base colour 1 the albedo is <= 1 (4 standard errors,
// plus float rounding), for metals at every angle and for dielectrics up to
// theta_o = 30 degrees; a pure Lambert material (metallic 0, specular 0)
// reflects its base colour at every angle.
//
// Not for dielectrics at grazing angles: the glTF fresnel_mix weights the
// diffuse lobe by 1 - F(v.h) with each diffuse direction's own half vector
// (F small) while the specular lobe reflects F(v.h) near the mirror (F large
// at grazing), so the albedo exceeds 1 from about 45 degrees on (1.0004 at
// 45, 1.025 at 60, 1.59 at 85 for a smooth surface). That is the model of the glTF spec, not
// a sampling error; DISABLED_DielectricWhiteFurnaceAtGrazing shows it.
TEST(Sampling, BrdfWhiteFurnace) {
  const float rough[] = {1.0f, 0.6f, 0.3f, 0.1f, 0.0f};
  const float aniso[] = {0.0f, 0.9f};
  const int n = 100000;
  double highest = 0.0;
  std::string highest_case;
  auto check = [&](const BrdfCase& c) {
    const auto [mean, se] = white_albedo(c, n);
    EXPECT_LE(mean, 1.0 + 4.0 * se + 1e-6) << c.name() << ": albedo " << mean << " +- " << se;
    if (mean > highest) {
      highest = mean;
      highest_case = c.name();
    }
  };
  for (float r : rough)
    for (float a : aniso) {
      for (float t : {0.0f, 60.0f, 85.0f}) check({r, a, 0.9f, 1.0f, t});
      for (float t : {0.0f, 30.0f}) check({r, a, 0.9f, 0.0f, t});
    }
  std::printf("[ furnace  ] highest albedo %.6f (%s)\n", highest, highest_case.c_str());

  // Pure Lambert: f cos / pdf is the base colour for every sample.
  const vec3 base(0.8f, 0.5f, 0.2f);
  for (float t : {0.0f, 30.0f, 60.0f, 85.0f, 89.9f}) {
    const BrdfSetup s = setup({0.5f, 0.0f, 0.0f, 0.0f, t}, base, 0.0f);
    ASSERT_EQ(specular_probability(s.p, dot(s.f.n, s.w_o)), 0.0f);
    Pcg32 rng(78);
    glm::dvec3 sum(0.0), sum2(0.0);
    for (int i = 0; i < n; ++i) {
      vec3 wi;
      if (!brdf_sample(s.p, s.f, s.w_o, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi)) continue;
      const glm::dvec3 v = dv(brdf_eval(s.p, s.f, s.w_o, wi)) * double(dot(s.f.n, wi)) /
                           double(brdf_pdf(s.p, s.f, s.w_o, wi));
      sum += v;
      sum2 += v * v;
    }
    for (int ch = 0; ch < 3; ++ch) {
      const double mean = sum[ch] / n, se = std::sqrt(std::max(0.0, sum2[ch] / n - mean * mean) / n);
      EXPECT_NEAR(mean, base[ch], 4.0 * se + 1e-5) << "theta_o " << t << " channel " << ch;
    }
  }
}

// The glTF dielectric gains energy at grazing view angles (see above):
// run with --gtest_also_run_disabled_tests to see the albedo per case.
TEST(Sampling, DISABLED_DielectricWhiteFurnaceAtGrazing) {
  for (float r : {1.0f, 0.6f, 0.3f, 0.1f, 0.0f})
    for (float t : {45.0f, 60.0f, 85.0f}) {
      const BrdfCase c{r, 0.0f, 0.0f, 0.0f, t};
      const auto [mean, se] = white_albedo(c, 100000);
      EXPECT_LE(mean, 1.0 + 4.0 * se + 1e-6) << c.name() << ": albedo " << mean << " +- " << se;
    }
}

// No NaN or Inf at the extremes: roughness 0 .. 1, anisotropy -1 .. 1 (glTF
// allows [0, 1]; a negative strength must not break either), grazing w_o and
// w_i (n.w = 1e-6), w_i == w_o, w_i == -w_o, w_o on and below the horizon.
TEST(Sampling, BrdfFiniteAtExtremes) {
  const Frame f = make_frame(vec3(0, 0, 1), vec3(1, 0, 0), 1.0f, 0.4f);
  const auto graze = [](float phi, float z) {
    return normalize(vec3(std::cos(phi) * std::sqrt(1.0f - z * z), std::sin(phi) * std::sqrt(1.0f - z * z), z));
  };
  std::vector<vec3> wos = {vec3(0, 0, 1), graze(0.3f, 0.5f), graze(1.2f, 1e-6f), graze(-2.0f, 1e-6f),
                           vec3(1, 0, 0), graze(0.7f, -1e-6f)};
  Pcg32 rng(99);
  int checked = 0;
  for (float r : {0.0f, 1e-4f, 0.01f, 0.5f, 1.0f})
    for (float a : {-1.0f, 0.0f, 1.0f})
      for (float m : {0.0f, 0.5f, 1.0f})
        for (const vec3& wo : wos) {
          const BrdfParams p = make_brdf_params(vec3(0.9f, 0.5f, 0.1f), m, r, a, 1.5f, 1.0f, vec3(1.0f));
          std::vector<vec3> wis = {wo, -wo, graze(2.5f, 1e-6f), graze(0.3f, 1e-6f), vec3(0, 0, 1),
                                   vec3(-wo.x, -wo.y, wo.z), vec3(wo.x, wo.y, -wo.z)};
          for (int i = 0; i < 64; ++i) {
            vec3 wi;
            brdf_sample(p, f, wo, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi);
            wis.push_back(wi);
          }
          for (int i = 0; i < 2000; ++i) {
            vec3 wi;
            const bool ok = brdf_sample(p, f, wo, vec3(rng.uniform(), rng.uniform(), rng.uniform()), wi);
            ASSERT_TRUE(finite3(wi)) << "r " << r << " a " << a << " m " << m;
            ASSERT_NEAR(length(wi), 1.0f, 1e-5f);
            if (ok) {
              const float pdf = brdf_pdf(p, f, wo, wi);
              ASSERT_TRUE(std::isfinite(pdf) && pdf > 0.0f) << "r " << r << " a " << a << " m " << m
                                                           << " wo.z " << wo.z << " wi.z " << wi.z << " pdf " << pdf;
              ASSERT_TRUE(finite3(brdf_eval(p, f, wo, wi)));
            }
          }
          for (const vec3& wi : wis) {
            const vec3 e = brdf_eval(p, f, wo, wi);
            const float pdf = brdf_pdf(p, f, wo, wi);
            ASSERT_TRUE(finite3(e) && e.x >= 0.0f && e.y >= 0.0f && e.z >= 0.0f)
                << "r " << r << " a " << a << " m " << m << " wo.z " << wo.z << " wi.z " << wi.z;
            ASSERT_TRUE(std::isfinite(pdf) && pdf >= 0.0f)
                << "r " << r << " a " << a << " m " << m << " wo.z " << wo.z << " wi.z " << wi.z;
            ++checked;
          }
        }
  EXPECT_GT(checked, 1000);
}

// ------------------------------------------------------------ cone_sample

// Uniform in the cone: chi-square over cells uniform in solid angle, u =
// (1 - cos theta) / (1 - cos a) and phi, both in the cancellation-free form.
TEST(Sampling, ConeSampleUniformChi2) {
  double weakest_p = 1.0;
  std::string weakest;
  int k = 0;
  for (const auto& [ax, s2d] : cone_cases()) {
    const float s2 = float(s2d);
    const double omc = double(s2) / (1.0 + std::sqrt(1.0 - double(s2)));  // exact 1 - cos a
    auto sampler = [s2, ax](Pcg32& rng, glm::dvec3& w) {
      w = dv(cone_sample(ax, s2, vec2(rng.uniform(), rng.uniform())));
      return true;
    };
    const double pdf_value = cone_pdf(s2);
    auto pdf = [pdf_value](const glm::dvec3&) { return pdf_value; };
    std::ostringstream name;
    name << "cone sin2 " << s2d << " axis (" << ax.x << "," << ax.y << "," << ax.z << ")";
    DirectionChart chart(dv(ax), glm::dvec3(1, 0, 0), omc);
    Chi2Options o;
    o.num_tests = kNumChi2Tests;
    // The float32 cone of cone_contains may exceed the exact one by ~1e-6.
    o.rim_tolerance = 1e-5;
    const Chi2Result r = vsl::test::chi2_direction_test(name.str(), chart, sampler, pdf, kSamples, 500 + k++, o);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.integral, 1.0, 1e-6) << name.str();
    EXPECT_EQ(r.outside_observed, 0) << r.message;
    if (r.p_value < weakest_p) {
      weakest_p = r.p_value;
      weakest = r.message;
    }
  }
  std::printf("[ weakest  ] %s\n", weakest.c_str());
}

TEST(Sampling, ConeSamplesAreInsideAndFinite) {
  for (const vec3& axis : kConeAxes)
    for (double s2d : kConeSin2) {
      const float s2 = float(s2d);
      Pcg32 rng(4242);
      std::int64_t outside = 0, bad = 0;
      double worst_u = 0.0;
      const double omc = double(s2) / (1.0 + std::sqrt(1.0 - double(s2)));
      const DirectionChart chart(dv(axis), glm::dvec3(1, 0, 0), omc);
      for (int i = 0; i < 1000000; ++i) {
        // Include the extremes of u: 0 and the largest value below 1.
        vec2 u(rng.uniform(), rng.uniform());
        if (i == 0) u = vec2(0.0f, 0.0f);
        if (i == 1) u = vec2(1.0f - 1.0f / 16777216.0f, 0.3f);
        const vec3 w = cone_sample(axis, s2, u);
        if (!finite3(w) || std::abs(length(w) - 1.0f) > 1e-6f) ++bad;
        if (!cone_contains(axis, s2, w)) ++outside;
        worst_u = std::max(worst_u, chart.coords(dv(w)).x);
      }
      EXPECT_EQ(bad, 0) << "sin2 " << s2d;
      EXPECT_EQ(outside, 0) << "sin2 " << s2d << " axis (" << axis.x << "," << axis.y << "," << axis.z
                            << "): samples outside cone_contains; largest (1-cos)/(1-cos a) " << worst_u;
      EXPECT_TRUE(std::isfinite(cone_pdf(s2)) && cone_pdf(s2) > 0.0f) << s2d;
    }
}

TEST(Sampling, ConeSolidAngleAccurate) {
  std::vector<double> s2s(std::begin(kConeSin2), std::end(kConeSin2));
  for (int e = -120; e <= 0; ++e) s2s.push_back(std::pow(10.0, e / 10.0));
  for (double s2 : {0.999999, 0.9999, 0.99, 0.9}) s2s.push_back(s2);
  for (double s2d : s2s) {
    const float s2 = float(s2d);
    const double exact = 2.0 * kPi * double(s2) / (1.0 + std::sqrt(1.0 - double(s2)));
    const double got = cone_solid_angle(s2);
    EXPECT_NEAR(got / exact, 1.0, 1e-6) << "sin2 " << s2d;
    EXPECT_NEAR(double(cone_pdf(s2)) * exact, 1.0, 1e-6) << "sin2 " << s2d;
    EXPECT_NEAR(cone_one_minus_cos(s2) / (exact / (2.0 * kPi)), 1.0, 1e-6) << "sin2 " << s2d;
  }
  // The ends: a point-like cone is not empty, and the hemisphere is 2 pi.
  EXPECT_GT(cone_solid_angle(1e-30f), 0.0f);
  EXPECT_NEAR(cone_solid_angle(1.0f), 2.0 * kPi, 1e-6);
}
