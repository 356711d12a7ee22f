// Monte Carlo bookkeeping for the light-tracer tests: per-path sums of the
// records' power by bounce, and ratio estimates with their standard errors,
// so that the assertions follow from the sample variance.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "host/light_tracer.h"
#include "host_scenes.h"

namespace vsl::host_test {

// X[k][i]: the power (channel sum) of path i's records with bounce k.
inline std::vector<std::vector<double>> power_by_bounce(const LightSet& set, int max_bounce) {
  const auto paths = path_ranges(set.lights);
  std::vector<std::vector<double>> x(std::size_t(max_bounce + 1), std::vector<double>(paths.size(), 0.0));
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = paths[i].first; j < paths[i].second; ++j) {
      const VirtualLight& l = set.lights[j];
      if (l.bounce <= max_bounce)
        x[std::size_t(l.bounce)][i] += double(l.phi.x) + double(l.phi.y) + double(l.phi.z);
    }
  return x;
}

struct Estimate {
  double value = 0.0;
  double se = 0.0;  // standard error
};

// sum_i x_i with its standard error (the x_i are independent per path).
inline Estimate total(const std::vector<double>& x) {
  const double n = double(x.size());
  double s = 0.0, s2 = 0.0;
  for (double v : x) s += v, s2 += v * v;
  const double mean = s / n;
  const double var = std::max(0.0, s2 / n - mean * mean) * n / (n - 1.0);
  return {s, std::sqrt(var * n)};
}

// sum y / sum x with the delta-method standard error.
inline Estimate ratio(const std::vector<double>& y, const std::vector<double>& x) {
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i];
  const double r = sy / sx;
  double e2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) e2 += (y[i] - r * x[i]) * (y[i] - r * x[i]);
  return {r, std::sqrt(e2) / sx};
}

}  // namespace vsl::host_test
