// MRCS refinement: sketched cluster costs and the cost-minimising split.
#include "host/mrcs_internal.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/random.h"

namespace vsl::mrcs_detail {

// Cost of a cluster in the sketch: (sum w_j |y_j|)^2 - |sum w_j y_j|^2 with
// w_j = |rho_j| and y_j the unit sketched direction (exact when unsketched).
double sketch_cost(const Columns& c, const std::vector<std::uint32_t>& mem,
                   std::vector<double>& v) {
  v.assign(c.dims, 0.0);
  double w = 0.0;
  for (std::uint32_t j : mem) {
    const double wj = c.norm[j];
    const float* d = c.d(j);
    w += wj * c.dir_norm[j];
    for (std::size_t k = 0; k < c.dims; ++k) v[k] += wj * double(d[k]);
  }
  double v2 = 0.0;
  for (double x : v) v2 += x * x;
  return w * w - v2;
}

// Splits `mem` (sorted by index, all of non-zero norm) into mem and `right`
// along a line of large spread: through a random member's farthest member b
// and b's farthest member e (squared distances of directions times norm),
// then kPowerIterations power iterations of the norm-weighted covariance of
// the directions. The cut is the one minimising the summed sketch cost of the
// halves (exact sweep over the sorted projections, O(|K| dims)). False if all directions are equal (no cut
// between distinct projections exists).
bool split_by_cost(const Columns& c, std::vector<std::uint32_t>& mem,
                   std::vector<std::uint32_t>& right, Pcg32& rng) {
  const std::size_t n = mem.size(), dims = c.dims;
  if (n < 2) return false;
  auto farthest = [&](std::uint32_t from, double& dist) {
    const float* f = c.d(from);
    std::uint32_t arg = from;
    dist = 0.0;
    for (std::uint32_t j : mem) {
      const float* d = c.d(j);
      double s = 0.0;
      for (std::size_t k = 0; k < dims; ++k) {
        const double e = double(d[k]) - double(f[k]);
        s += e * e;
      }
      s *= c.norm[j];
      if (s > dist) {
        dist = s;
        arg = j;
      }
    }
    return arg;
  };
  double dist = 0.0;
  const std::uint32_t a = mem[below(rng, n)];
  const std::uint32_t b = farthest(a, dist);
  const std::uint32_t e = farthest(b, dist);
  if (!(dist > 0.0)) return false;
  std::vector<double> line(dims);
  for (std::size_t k = 0; k < dims; ++k) line[k] = double(c.d(e)[k]) - double(c.d(b)[k]);
  {  // sharpen it towards the principal axis of the norm-weighted directions
    std::vector<double> mu(dims, 0.0), next(dims);
    double wsum = 0.0;
    for (std::uint32_t j : mem) {
      const float* d = c.d(j);
      wsum += c.norm[j];
      for (std::size_t k = 0; k < dims; ++k) mu[k] += c.norm[j] * double(d[k]);
    }
    for (double& x : mu) x /= wsum;
    for (int it = 0; it < kPowerIterations; ++it) {
      std::fill(next.begin(), next.end(), 0.0);
      for (std::uint32_t j : mem) {
        const float* d = c.d(j);
        double p = 0.0;
        for (std::size_t k = 0; k < dims; ++k) p += (double(d[k]) - mu[k]) * line[k];
        p *= c.norm[j];
        for (std::size_t k = 0; k < dims; ++k) next[k] += p * (double(d[k]) - mu[k]);
      }
      double n2 = 0.0;
      for (double x : next) n2 += x * x;
      if (!(n2 > 0.0)) break;
      const double inv = 1.0 / std::sqrt(n2);
      for (std::size_t k = 0; k < dims; ++k) line[k] = next[k] * inv;
    }
  }
  std::vector<std::pair<double, std::uint32_t>> order(n);
  std::vector<double> vt(dims, 0.0), vl(dims, 0.0);
  double wt = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const std::uint32_t j = mem[t];
    const float* d = c.d(j);
    double p = 0.0;
    for (std::size_t k = 0; k < dims; ++k) {
      p += double(d[k]) * line[k];
      vt[k] += c.norm[j] * double(d[k]);
    }
    wt += c.norm[j] * c.dir_norm[j];
    order[t] = {p, j};
  }
  std::sort(order.begin(), order.end());
  double wl = 0.0, best = std::numeric_limits<double>::infinity();
  std::size_t cut = 0;
  for (std::size_t t = 0; t + 1 < n; ++t) {
    const std::uint32_t j = order[t].second;
    const float* d = c.d(j);
    wl += c.norm[j] * c.dir_norm[j];
    for (std::size_t k = 0; k < dims; ++k) vl[k] += c.norm[j] * double(d[k]);
    if (!(order[t].first < order[t + 1].first)) continue;
    double l2 = 0.0, r2 = 0.0;
    for (std::size_t k = 0; k < dims; ++k) {
      const double r = vt[k] - vl[k];
      l2 += vl[k] * vl[k];
      r2 += r * r;
    }
    const double wr = wt - wl, cost = (wl * wl - l2) + (wr * wr - r2);
    if (cost < best) {
      best = cost;
      cut = t + 1;
    }
  }
  if (cut == 0) return false;
  mem.clear();
  right.clear();
  for (std::size_t t = 0; t < n; ++t) (t < cut ? mem : right).push_back(order[t].second);
  std::sort(mem.begin(), mem.end());
  std::sort(right.begin(), right.end());
  return true;
}


}  // namespace vsl::mrcs_detail
