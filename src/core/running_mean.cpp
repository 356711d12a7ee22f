#include "core/running_mean.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vsl {

namespace {
double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }
}  // namespace

void RunningMean::reset(int width, int height) {
  w_ = width, h_ = height, n_ = 0;
  error_ = -1.0;
  sum_.assign(std::size_t(width) * height * 3, 0.0);
  lum_sq_.assign(std::size_t(width) * height, 0.0);
}

void RunningMean::add(const Image& img) {
  if (img.width != w_ || img.height != h_) fail("running mean: a ", img.width, "x", img.height, " render for a ", w_, "x", h_, " mean");
  for (std::size_t i = 0; i < lum_sq_.size(); ++i) {
    const float* p = img.rgba.data() + 4 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;  // counted by --check
    for (int c = 0; c < 3; ++c) sum_[3 * i + c] += p[c];
    const double y = luminance(p[0], p[1], p[2]);
    lum_sq_[i] += y * y;
  }
  ++n_;
  error_ = estimate();
}

Image RunningMean::mean() const {
  Image out(w_, h_);
  const double inv = n_ > 0 ? 1.0 / n_ : 0.0;
  for (std::size_t i = 0; i < lum_sq_.size(); ++i) {
    for (int c = 0; c < 3; ++c) out.rgba[4 * i + c] = float(sum_[3 * i + c] * inv);
    out.rgba[4 * i + 3] = 1.0f;
  }
  return out;
}

double RunningMean::estimate() const {
  if (n_ < 4) return -1.0;  // fewer samples say little about heavy-tailed noise
  // The median over pixels: a typical pixel's error, not the rare column
  // spike's (whose variance estimate jumps as it arrives). The floor keeps
  // black pixels from counting as unconverged.
  std::vector<double> e(lum_sq_.size());
  for (std::size_t i = 0; i < lum_sq_.size(); ++i) {
    const double m = luminance(sum_[3 * i], sum_[3 * i + 1], sum_[3 * i + 2]) / n_;
    const double var = std::max(0.0, (lum_sq_[i] / n_ - m * m) * n_ / (n_ - 1));
    e[i] = std::sqrt(var / n_) / (std::abs(m) + 1e-3);
  }
  if (e.empty()) return 0.0;
  std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(e.size() / 2), e.end());
  return e[e.size() / 2];
}

}  // namespace vsl
