// Chi-square goodness-of-fit test for samplers of directions on the sphere:
// a sampler's histogram over (1 - cos theta, phi) cells about an axis is
// compared with the counts that its claimed density predicts, integrated
// numerically in double precision. Reimplemented after the idea of the
// chi-square tests in Mitsuba and pbrt-v4 (no code taken from either).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/random.h"

namespace vsl::test {

// Regularized incomplete gamma functions P(a, x) and Q(a, x) = 1 - P(a, x),
// a > 0, x >= 0 (series for x < a + 1, Lentz continued fraction above).
double gamma_p(double a, double x);
double gamma_q(double a, double x);
// Upper tail of the chi-square distribution: Pr[X >= chi2] for `dof` degrees.
double chi2_p_value(double chi2, double dof);

// Coordinates of directions about `axis`: u = (1 - cos theta) / omc_max in
// [0, 1] and phi in [0, 2 pi) from `ref` (projected) toward axis x ref.
// 1 - cos theta is taken as |w - axis|^2 / 2 in double, so cones of any
// width keep their resolution (no 1 - cos cancellation).
class DirectionChart {
 public:
  DirectionChart(glm::dvec3 axis, glm::dvec3 ref, double omc_max);
  // (u, phi) of w; w is normalised here (float samples need not be unit).
  glm::dvec2 coords(const glm::dvec3& w) const;
  glm::dvec3 direction(double u, double phi) const;
  double omc_max() const { return omc_max_; }
  const glm::dvec3& axis() const { return axis_; }

 private:
  glm::dvec3 axis_, t_, b_;
  double omc_max_;
};

using DirectionPdf = std::function<double(const glm::dvec3& w)>;
// Draws one direction; false means the sampler rejected it (the sample then
// counts in the "outside" cell, whose expected share is 1 - integral).
using DirectionSampler = std::function<bool(Pcg32& rng, glm::dvec3& w)>;

// Integral of pdf over the chart cell [u0,u1] x [phi0,phi1] (solid angle
// measure), adaptive: 5x5 Gauss-Legendre against its four children, split
// until they agree to abs_tol (halved per level) or to rel_tol of the cell,
// depth <= 10. The default rel_tol keeps the refinement off the float32
// noise of the pdfs under test (~1e-7, more for sharp lobes) while staying
// far below the statistical error of a chi-square cell.
double integrate_cell(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                      double phi0, double phi1, double abs_tol, double rel_tol = 1e-5);

// Integral of pdf over u in [u0, u1] (all phi), starting from n_u x n_phi
// cells uniform in sqrt(u) (denser toward the axis) and refining each; the
// abs_tol is shared among the cells.
double integrate_region(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                        int n_u, int n_phi, double abs_tol, double rel_tol = 1e-5);

struct Chi2Options {
  int n_u = 20;    // bands in u
  int n_phi = 40;  // cells per band in phi
  // > 0: the band and phi edges are quantiles of a mixture of the uniform
  // distribution (weight 1 - pilot_mix) and the empirical one of this many
  // pilot samples drawn on an independent stream, so sharp lobes get many
  // cells. The test samples never influence the cells.
  std::int64_t pilot_samples = 0;
  double pilot_mix = 0.5;
  double min_expected = 5.0;   // cells below this are pooled
  double significance = 0.01;  // family-wise level ...
  int num_tests = 1;           // ... split over this many tests (Bonferroni)
  // Samples with 1 < u <= 1 + rim_tolerance count in the outermost band
  // (float rounding at a cone's rim); 0 keeps them outside.
  double rim_tolerance = 0.0;
  // Absolute integration tolerance on the total probability (spread over
  // the cells): far below the statistical resolution 1 / sqrt(samples).
  double integration_tol = 1e-8;
  // Parallel sampling in this many fixed chunks (own PCG32 stream each), so
  // the result depends on the seed only, not on the number of threads.
  int chunks = 8;
  bool dump_on_failure = true;  // write a text table and a PGM to the temp dir
  // (The environment variable VSL_CHI2_VERBOSE prints every result.)
};

struct Chi2Result {
  std::string name;
  bool passed = false;
  double chi2 = 0.0;
  int dof = 0;
  double p_value = 0.0;
  double threshold = 0.0;  // significance / num_tests
  double integral = 0.0;   // integral of the pdf over the binned domain
  std::int64_t samples = 0;
  std::int64_t outside_observed = 0;  // rejected or beyond the domain
  double outside_expected = 0.0;
  std::int64_t rim_clamped = 0;
  std::int64_t non_finite = 0;  // non-finite directions (counted outside)
  int cells = 0;                // after pooling
  int pooled = 0;               // cells merged into the pool
  std::string message;          // one-line summary; details on failure
};

Chi2Result chi2_direction_test(const std::string& name, const DirectionChart& chart,
                               const DirectionSampler& sampler, const DirectionPdf& pdf,
                               std::int64_t n_samples, std::uint64_t seed, const Chi2Options& opt);

}  // namespace vsl::test
