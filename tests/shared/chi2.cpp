#include "shared/chi2.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <thread>

namespace vsl::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// ln of the common factor x^a e^-x / Gamma(a).
double gamma_prefactor_log(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

// P(a, x) by its power series; converges fast for x < a + 1.
double gamma_p_series(double a, double x) {
  double ap = a;
  double term = 1.0 / a;
  double sum = term;
  for (int n = 0; n < 100000; ++n) {
    ap += 1.0;
    term *= x / ap;
    sum += term;
    if (std::abs(term) < std::abs(sum) * 1e-17) break;
  }
  return sum * std::exp(gamma_prefactor_log(a, x));
}

// Q(a, x) by its continued fraction (modified Lentz); for x >= a + 1.
double gamma_q_fraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return std::exp(gamma_prefactor_log(a, x)) * h;
}

// 5-point Gauss-Legendre on [-1, 1].
constexpr double kGlX[5] = {-0.9061798459386639928, -0.5384693101056830910, 0.0,
                            0.5384693101056830910, 0.9061798459386639928};
constexpr double kGlW[5] = {0.2369268850561890875, 0.4786286704993664680, 0.5688888888888888889,
                            0.4786286704993664680, 0.2369268850561890875};

double gauss_cell(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                  double p0, double p1) {
  const double hu = 0.5 * (u1 - u0), cu = 0.5 * (u1 + u0);
  const double hp = 0.5 * (p1 - p0), cp = 0.5 * (p1 + p0);
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double u = cu + hu * kGlX[i];
    double row = 0.0;
    for (int j = 0; j < 5; ++j) row += kGlW[j] * pdf(chart.direction(u, cp + hp * kGlX[j]));
    sum += kGlW[i] * row;
  }
  // d(omega) = d(cos theta) d(phi) = omc_max du dphi.
  return sum * hu * hp * chart.omc_max();
}

double adapt_cell(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                  double p0, double p1, double whole, double tol, double rel, int depth) {
  const double um = 0.5 * (u0 + u1), pm = 0.5 * (p0 + p1);
  const double c[4] = {gauss_cell(chart, pdf, u0, um, p0, pm), gauss_cell(chart, pdf, um, u1, p0, pm),
                       gauss_cell(chart, pdf, u0, um, pm, p1), gauss_cell(chart, pdf, um, u1, pm, p1)};
  const double parts = c[0] + c[1] + c[2] + c[3];
  if (depth >= 10 || std::abs(parts - whole) <= std::max(tol, rel * std::abs(parts))) return parts;
  const double t = 0.5 * tol;  // sqrt(4) children: errors add like a random walk
  return adapt_cell(chart, pdf, u0, um, p0, pm, c[0], t, rel, depth + 1) +
         adapt_cell(chart, pdf, um, u1, p0, pm, c[1], t, rel, depth + 1) +
         adapt_cell(chart, pdf, u0, um, pm, p1, c[2], t, rel, depth + 1) +
         adapt_cell(chart, pdf, um, u1, pm, p1, c[3], t, rel, depth + 1);
}

// Inverse of the mixture CDF F(x) = mix * F_emp(x) + (1 - mix) (x - lo) / (hi - lo)
// at the n + 1 levels k / n; `sorted` holds the pilot values in [lo, hi].
std::vector<double> mixture_edges(const std::vector<double>& sorted, double lo, double hi, int n,
                                  double mix) {
  std::vector<double> e(n + 1);
  e[0] = lo;
  e[n] = hi;
  if (sorted.empty()) mix = 0.0;
  const double m = double(sorted.size());
  auto cdf = [&](double x) {
    const double emp =
        sorted.empty() ? 0.0 : double(std::upper_bound(sorted.begin(), sorted.end(), x) - sorted.begin()) / m;
    return mix * emp + (1.0 - mix) * (x - lo) / (hi - lo);
  };
  for (int k = 1; k < n; ++k) {
    const double level = double(k) / n;
    double a = lo, b = hi;
    for (int it = 0; it < 60 && b - a > 1e-13 * (hi - lo); ++it) {
      const double mid = 0.5 * (a + b);
      (cdf(mid) < level ? a : b) = mid;
    }
    e[k] = 0.5 * (a + b);
  }
  return e;
}

std::string sanitize(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return r.substr(0, 120);
}

struct Grid {
  std::vector<double> u_edges;                 // n_u + 1
  std::vector<std::vector<double>> phi_edges;  // n_u x (n_phi + 1)
};

int find_interval(const std::vector<double>& edges, double x) {
  // Index i with edges[i] <= x < edges[i+1], clamped to the valid range.
  const auto it = std::upper_bound(edges.begin() + 1, edges.end() - 1, x);
  return int(it - (edges.begin() + 1));
}

}  // namespace

double gamma_p(double a, double x) {
  if (!(x > 0.0)) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_fraction(a, x);
}

double gamma_q(double a, double x) {
  if (!(x > 0.0)) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_fraction(a, x);
}

double chi2_p_value(double chi2, double dof) {
  if (std::isnan(chi2)) return 0.0;
  return gamma_q(0.5 * dof, 0.5 * chi2);
}

DirectionChart::DirectionChart(glm::dvec3 axis, glm::dvec3 ref, double omc_max)
    : axis_(glm::normalize(axis)), omc_max_(omc_max) {
  glm::dvec3 t = ref - axis_ * glm::dot(ref, axis_);
  if (glm::dot(t, t) < 1e-20) {
    t = std::abs(axis_.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    t -= axis_ * glm::dot(t, axis_);
  }
  t_ = glm::normalize(t);
  b_ = glm::cross(axis_, t_);
}

glm::dvec2 DirectionChart::coords(const glm::dvec3& w) const {
  const glm::dvec3 d = w / glm::length(w) - axis_;
  const double omc = 0.5 * glm::dot(d, d);  // exact 1 - cos theta for unit w
  double phi = std::atan2(glm::dot(d, b_), glm::dot(d, t_));
  if (phi < 0.0) phi += kTwoPi;
  if (phi >= kTwoPi) phi = 0.0;
  return {omc / omc_max_, phi};
}

glm::dvec3 DirectionChart::direction(double u, double phi) const {
  const double omc = u * omc_max_;
  const double sin_t = std::sqrt(std::max(0.0, omc * (2.0 - omc)));
  return axis_ * (1.0 - omc) + (t_ * std::cos(phi) + b_ * std::sin(phi)) * sin_t;
}

double integrate_cell(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                      double phi0, double phi1, double abs_tol, double rel_tol) {
  const double whole = gauss_cell(chart, pdf, u0, u1, phi0, phi1);
  return adapt_cell(chart, pdf, u0, u1, phi0, phi1, whole, abs_tol, rel_tol, 0);
}

double integrate_region(const DirectionChart& chart, const DirectionPdf& pdf, double u0, double u1,
                        int n_u, int n_phi, double abs_tol, double rel_tol) {
  const double tol = abs_tol / std::sqrt(double(n_u) * n_phi);
  const double s0 = std::sqrt(u0), s1 = std::sqrt(u1);
  double sum = 0.0;
  for (int i = 0; i < n_u; ++i) {
    const double a = s0 + (s1 - s0) * i / n_u, b = s0 + (s1 - s0) * (i + 1) / n_u;
    for (int j = 0; j < n_phi; ++j)
      sum += integrate_cell(chart, pdf, a * a, b * b, kTwoPi * j / n_phi, kTwoPi * (j + 1) / n_phi, tol,
                            rel_tol);
  }
  return sum;
}

Chi2Result chi2_direction_test(const std::string& name, const DirectionChart& chart,
                               const DirectionSampler& sampler, const DirectionPdf& pdf,
                               std::int64_t n_samples, std::uint64_t seed, const Chi2Options& opt) {
  Chi2Result res;
  res.name = name;
  res.samples = n_samples;
  res.threshold = opt.significance / std::max(1, opt.num_tests);
  const int nu = opt.n_u, np = opt.n_phi, ncell = nu * np;
  const int chunks = std::max(1, opt.chunks);
  const int threads = std::max(1, std::min<int>(chunks, int(std::thread::hardware_concurrency())));

  // Runs `work(chunk, rng, count)` for every chunk, in parallel.
  auto for_chunks = [&](std::int64_t total, std::uint64_t stream_base, const auto& work) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int c = t; c < chunks; c += threads) {
          const std::int64_t begin = total * c / chunks, end = total * (c + 1) / chunks;
          Pcg32 rng(seed, stream_base + std::uint64_t(c));
          work(c, rng, end - begin);
        }
      });
    for (auto& th : pool) th.join();
  };

  // 1. Cells: uniform, or adapted to an independent pilot run.
  Grid grid;
  {
    std::vector<glm::dvec2> pilot;
    if (opt.pilot_samples > 0) {
      std::vector<std::vector<glm::dvec2>> parts(chunks);
      for_chunks(opt.pilot_samples, 0x51ed270bull << 8, [&](int c, Pcg32& rng, std::int64_t count) {
        glm::dvec3 w;
        for (std::int64_t i = 0; i < count; ++i) {
          if (!sampler(rng, w) || !std::isfinite(w.x + w.y + w.z)) continue;
          const glm::dvec2 uc = chart.coords(w);
          if (uc.x <= 1.0) parts[c].push_back(uc);
        }
      });
      for (auto& p : parts) pilot.insert(pilot.end(), p.begin(), p.end());
    }
    std::vector<double> us;
    us.reserve(pilot.size());
    for (const auto& p : pilot) us.push_back(p.x);
    std::sort(us.begin(), us.end());
    grid.u_edges = mixture_edges(us, 0.0, 1.0, nu, opt.pilot_mix);
    grid.phi_edges.resize(nu);
    std::vector<std::vector<double>> band_phi(nu);
    for (const auto& p : pilot) band_phi[find_interval(grid.u_edges, p.x)].push_back(p.y);
    for (int i = 0; i < nu; ++i) {
      auto& v = band_phi[i];
      std::sort(v.begin(), v.end());
      if (int(v.size()) < 4 * np) v.clear();  // too few to say anything: uniform
      grid.phi_edges[i] = mixture_edges(v, 0.0, kTwoPi, np, opt.pilot_mix);
    }
  }

  // 2. Observed counts (cell ncell is "outside": rejected or beyond u = 1).
  std::vector<std::int64_t> observed(ncell + 1, 0);
  {
    std::vector<std::vector<std::int64_t>> hist(chunks, std::vector<std::int64_t>(ncell + 1, 0));
    std::vector<std::int64_t> rim(chunks, 0), bad(chunks, 0);
    for_chunks(n_samples, 1, [&](int c, Pcg32& rng, std::int64_t count) {
      auto& h = hist[c];
      glm::dvec3 w;
      for (std::int64_t i = 0; i < count; ++i) {
        if (!sampler(rng, w)) {
          ++h[ncell];
          continue;
        }
        if (!std::isfinite(w.x + w.y + w.z) || glm::dot(w, w) == 0.0) {
          ++bad[c];
          ++h[ncell];
          continue;
        }
        glm::dvec2 uc = chart.coords(w);
        if (uc.x > 1.0) {
          if (uc.x > 1.0 + opt.rim_tolerance) {
            ++h[ncell];
            continue;
          }
          ++rim[c];
          uc.x = 1.0;
        }
        const int bu = find_interval(grid.u_edges, uc.x);
        const int bp = find_interval(grid.phi_edges[bu], uc.y);
        ++h[bu * np + bp];
      }
    });
    for (int c = 0; c < chunks; ++c) {
      for (int k = 0; k <= ncell; ++k) observed[k] += hist[c][k];
      res.rim_clamped += rim[c];
      res.non_finite += bad[c];
    }
  }

  // 3. Expected counts.
  std::vector<double> expected(ncell + 1, 0.0);
  const double cell_tol = opt.integration_tol / std::sqrt(double(ncell));
  double integral = 0.0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < np; ++j) {
      const double p = integrate_cell(chart, pdf, grid.u_edges[i], grid.u_edges[i + 1],
                                      grid.phi_edges[i][j], grid.phi_edges[i][j + 1], cell_tol);
      integral += p;
      expected[i * np + j] = p * double(n_samples);
    }
  res.integral = integral;
  expected[ncell] = std::max(0.0, 1.0 - integral) * double(n_samples);
  res.outside_observed = observed[ncell];
  res.outside_expected = expected[ncell];

  // 4. Pool the cells with small expectations (smallest first) until the
  // pool itself expects at least min_expected.
  std::vector<int> order(ncell + 1);
  for (int k = 0; k <= ncell; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  double pool_e = 0.0, pool_o = 0.0, chi2 = 0.0;
  int cells = 0, pooled = 0;
  std::vector<double> contribution(ncell + 1, 0.0);
  for (int k : order) {
    if (expected[k] < opt.min_expected || (pooled > 0 && pool_e < opt.min_expected)) {
      pool_e += expected[k];
      pool_o += double(observed[k]);
      ++pooled;
      continue;
    }
    const double d = double(observed[k]) - expected[k];
    contribution[k] = d * d / expected[k];
    chi2 += contribution[k];
    ++cells;
  }
  double pool_contribution = 0.0;
  if (pooled > 0) {
    if (pool_e > 0.0) {
      pool_contribution = (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
    } else if (pool_o > 0.0) {
      pool_contribution = std::numeric_limits<double>::infinity();  // samples where the pdf is 0
    }
    chi2 += pool_contribution;
    ++cells;
  }
  res.chi2 = chi2;
  res.cells = cells;
  res.pooled = pooled;
  res.dof = std::max(1, cells - 1);
  res.p_value = chi2_p_value(chi2, res.dof);
  res.passed = res.p_value >= res.threshold && res.non_finite == 0;

  std::ostringstream msg;
  msg << std::setprecision(4) << name << ": chi2 " << chi2 << " dof " << res.dof << " p " << res.p_value
      << (res.passed ? " >= " : " < ") << res.threshold << " (N " << n_samples << ", integral "
      << std::setprecision(8) << integral << std::setprecision(4) << ", outside " << res.outside_observed
      << " vs " << res.outside_expected << ", pooled " << pooled << ", rim " << res.rim_clamped << ")";
  if (res.non_finite > 0) msg << ", " << res.non_finite << " NON-FINITE samples";
  if (!res.passed) {
    // The cells that contribute most.
    std::vector<int> worst;
    for (int k = 0; k <= ncell; ++k)
      if (contribution[k] > 0.0) worst.push_back(k);
    std::sort(worst.begin(), worst.end(), [&](int a, int b) { return contribution[a] > contribution[b]; });
    msg << "\n  pool: " << pooled << " cells, observed " << pool_o << " expected " << pool_e;
    for (size_t i = 0; i < std::min<size_t>(8, worst.size()); ++i) {
      const int k = worst[i];
      msg << "\n  cell ";
      if (k == ncell) {
        msg << "outside";
      } else {
        const int bu = k / np, bp = k % np;
        msg << "u [" << grid.u_edges[bu] << ", " << grid.u_edges[bu + 1] << "] phi ["
            << grid.phi_edges[bu][bp] << ", " << grid.phi_edges[bu][bp + 1] << "]";
      }
      msg << ": observed " << observed[k] << " expected " << expected[k] << " (chi2 " << contribution[k] << ")";
    }
    if (opt.dump_on_failure) {
      std::error_code ec;
      const auto dir = std::filesystem::temp_directory_path(ec);
      if (!ec) {
        const auto base = dir / ("vsl_chi2_" + sanitize(name));
        std::ofstream txt(base.string() + ".txt");
        txt << msg.str() << "\n\n# band u0 u1 phi0 phi1 observed expected\n";
        for (int i = 0; i < nu; ++i)
          for (int j = 0; j < np; ++j)
            txt << i << ' ' << grid.u_edges[i] << ' ' << grid.u_edges[i + 1] << ' ' << grid.phi_edges[i][j]
                << ' ' << grid.phi_edges[i][j + 1] << ' ' << observed[i * np + j] << ' '
                << expected[i * np + j] << '\n';
        txt << "outside " << observed[ncell] << ' ' << expected[ncell] << '\n';
        // Observed (left) and expected (right) counts per cell, one row per
        // band, 4x4 pixels per cell.
        const int s = 4, w = (2 * np + 1) * s, h = nu * s;
        double peak = 1.0;
        for (int k = 0; k < ncell; ++k) peak = std::max({peak, double(observed[k]), expected[k]});
        std::vector<unsigned char> img(size_t(w) * h, 0);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const int cx = x / s, cy = y / s;
            double v = 0.0;
            if (cx < np) v = double(observed[cy * np + cx]);
            else if (cx > np) v = expected[cy * np + (cx - np - 1)];
            img[size_t(y) * w + x] = (unsigned char)std::lround(255.0 * std::clamp(v / peak, 0.0, 1.0));
          }
        std::ofstream pgm(base.string() + ".pgm", std::ios::binary);
        pgm << "P5\n" << w << ' ' << h << "\n255\n";
        pgm.write(reinterpret_cast<const char*>(img.data()), std::streamsize(img.size()));
        msg << "\n  tables written to " << base.string() << ".{txt,pgm}";
      }
    }
  }
  res.message = msg.str();
  if (std::getenv("VSL_CHI2_VERBOSE") != nullptr) std::printf("[ chi2     ] %s\n", res.message.c_str());
  return res;
}

}  // namespace vsl::test
