// Comparing Monte Carlo estimators with tolerances from their own noise:
// region means of images, their standard errors over independent runs
// (seeds), and the agreement test |a - b| <= z sqrt(se_a^2 + se_b^2) plus a
// stated relative bias.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/image.h"

namespace vsl::test {

// A window of the image in fractions of its size, [x0, x1) x [y0, y1).
struct Region {
  std::string name;
  float x0 = 0.0f, x1 = 1.0f, y0 = 0.0f, y1 = 1.0f;
};

inline Region whole_image() { return {"image", 0.0f, 1.0f, 0.0f, 1.0f}; }

// The pixels a region covers (at least one).
struct PixelBox {
  int x0, x1, y0, y1;
};

inline PixelBox pixels_of(const Region& r, int width, int height) {
  PixelBox b{int(std::floor(r.x0 * width)), int(std::ceil(r.x1 * width)), int(std::floor(r.y0 * height)),
             int(std::ceil(r.y1 * height))};
  b.x0 = std::clamp(b.x0, 0, width - 1);
  b.y0 = std::clamp(b.y0, 0, height - 1);
  b.x1 = std::clamp(b.x1, b.x0 + 1, width);
  b.y1 = std::clamp(b.y1, b.y0 + 1, height);
  return b;
}

// Mean over the region's pixels of the mean of R, G and B.
inline double region_mean(const Image& img, const Region& r) {
  const PixelBox b = pixels_of(r, img.width, img.height);
  double s = 0.0;
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x) {
      const float* p = img.at(x, y);
      s += (double(p[0]) + p[1] + p[2]) / 3.0;
    }
  return s / (double(b.x1 - b.x0) * (b.y1 - b.y0));
}

// The mean of independent estimates and its standard error.
struct Estimate {
  double mean = 0.0;
  double se = 0.0;
  int runs = 0;
};

inline Estimate estimate_of(const std::vector<double>& runs) {
  Estimate e;
  e.runs = int(runs.size());
  if (runs.empty()) return e;
  for (double v : runs) e.mean += v;
  e.mean /= double(runs.size());
  if (runs.size() > 1) {
    double ss = 0.0;
    for (double v : runs) ss += (v - e.mean) * (v - e.mean);
    e.se = std::sqrt(ss / double(runs.size() - 1) / double(runs.size()));
  }
  return e;
}

// One estimate per region from a set of independent images.
inline std::vector<Estimate> region_estimates(const std::vector<Image>& runs, const std::vector<Region>& regions) {
  std::vector<Estimate> out;
  for (const Region& r : regions) {
    std::vector<double> v;
    for (const Image& img : runs) v.push_back(region_mean(img, r));
    out.push_back(estimate_of(v));
  }
  return out;
}

// The allowed difference between two estimates: z combined standard errors
// plus a relative bias of the larger mean (the documented difference between
// the estimators), plus an absolute floor for regions that are ~black.
inline double allowed_difference(const Estimate& a, const Estimate& b, double z, double rel_bias,
                                 double abs_floor) {
  return z * std::sqrt(a.se * a.se + b.se * b.se) + rel_bias * std::max(std::abs(a.mean), std::abs(b.mean)) +
         abs_floor;
}

inline bool agree(const Estimate& a, const Estimate& b, double z, double rel_bias, double abs_floor) {
  return std::abs(a.mean - b.mean) <= allowed_difference(a, b, z, rel_bias, abs_floor);
}

inline std::string describe(const Estimate& e) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.5g +- %.2g (%d runs)", e.mean, e.se, e.runs);
  return buf;
}

}  // namespace vsl::test
