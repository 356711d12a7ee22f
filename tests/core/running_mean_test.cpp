// The running mean of progressive passes and its convergence estimate: the mean is the
// average; for Gaussian noise of known sigma the estimate matches
// sigma / sqrt(n) / mean within its sampling error; no noise gives 0.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "core/running_mean.h"
#include "core/error.h"

namespace vsl {
namespace {

Image constant(int w, int h, float v) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i % 4 == 3) ? 1.0f : v;
  return img;
}

TEST(RunningMean, MeanIsTheAverage) {
  RunningMean p;
  p.reset(3, 2);
  p.add(constant(3, 2, 1.0f));
  p.add(constant(3, 2, 2.0f));
  p.add(constant(3, 2, 6.0f));
  const Image m = p.mean();
  EXPECT_EQ(p.count(), 3);
  for (std::size_t i = 0; i < m.rgba.size(); ++i) EXPECT_FLOAT_EQ(m.rgba[i], i % 4 == 3 ? 1.0f : 3.0f);
  EXPECT_LT(p.relative_error(), 0.0);  // three images: not yet estimated
  EXPECT_THROW(p.add(constant(2, 2, 1.0f)), Error);
}

TEST(RunningMean, RelativeErrorMatchesGaussianNoise) {
  const int W = 64, H = 64, n = 16;
  const float mean = 2.0f, sigma = 0.4f;
  Pcg32 rng(7, 1);
  RunningMean p;
  p.reset(W, H);
  for (int k = 0; k < n; ++k) {
    Image img(W, H);
    for (int i = 0; i < W * H; ++i) {
      // Box-Muller; the same noise in R, G, B so luminance carries sigma.
      const float u1 = std::max(rng.uniform(), 1e-7f), u2 = rng.uniform();
      const float g = std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * float(M_PI) * u2);
      for (int c = 0; c < 3; ++c) img.rgba[4 * i + c] = mean + sigma * g;
      img.rgba[4 * i + 3] = 1.0f;
    }
    p.add(img);
  }
  // The median of the sample standard deviation with 15 degrees of freedom
  // is sigma * sqrt(chi2_median(15) / 15) = 0.978 sigma.
  const double expected = 0.978 * sigma / std::sqrt(double(n)) / (mean + 1e-3);
  EXPECT_NEAR(p.relative_error(), expected, 0.03 * expected);
  RunningMean q;
  q.reset(4, 4);
  for (int k = 0; k < 5; ++k) q.add(constant(4, 4, 0.5f));
  EXPECT_NEAR(q.relative_error(), 0.0, 1e-6);
}

}  // namespace
}  // namespace vsl
