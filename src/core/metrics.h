// Image error metrics: an image against a reference of the same size, over
// R, G and B (alpha ignored), accumulated in double. The relative measures
// use the convention of the sweeps (docs/many-light.md, docs/radius.md):
// (x - r)^2 / (r^2 + 0.01), so dark reference pixels do not dominate.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"

namespace vsl {

// The 0.01 in the relative squared error (x - r)^2 / (r^2 + kRelEpsilon).
inline constexpr double kRelEpsilon = 0.01;
// Default per-pixel relative squared error above which a pixel counts in
// fraction_over (about 10 % error on a bright pixel).
inline constexpr double kDefaultErrorThreshold = 0.01;

struct Metrics {
  // Averages over the finite pixels (pixels - nonfinite) and their 3 channels.
  double rmse = 0.0;             // sqrt(mean (x - r)^2)
  double relmse = 0.0;           // mean (x - r)^2 / (r^2 + 0.01)
  double smape = 0.0;            // mean |x - r| / (|x| + |r|), 0 where both are 0; in [0, 1]
  double mae = 0.0;              // mean |x - r|
  double luminance_ratio = 1.0;  // mean Rec. 709 luminance of x / that of r (0/0 = 1)
  double fraction_over = 0.0;    // pixels whose RGB-mean relative squared error > threshold,
                                 // as a fraction of the finite pixels
  std::uint64_t nonfinite = 0;   // pixels of the image with a NaN or Inf in R, G or B (excluded)
  std::uint64_t pixels = 0;      // width * height
};

// Names in the order they are printed and written.
const std::vector<std::string>& metric_names();
// (name, value) for each of metric_names(), in that order.
std::vector<std::pair<std::string, double>> metric_values(const Metrics& m);

// Throws vsl::Error if the sizes differ, either image is invalid, or the
// reference has a non-finite R, G or B value. With no finite pixel left the
// averages are NaN.
Metrics compare_images(const Image& img, const Image& ref, double threshold = kDefaultErrorThreshold);

// Per channel (x - r)^2 / (r^2 + 0.01) in R, G, B; alpha 1. A non-finite
// image value gives a non-finite error. Same checks as compare_images.
Image relative_error_image(const Image& img, const Image& ref);

}  // namespace vsl
