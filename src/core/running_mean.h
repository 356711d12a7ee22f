// The running mean of a progressive render's passes (vsl-progressive, the
// viewer's batches), and how far it has converged: the standard error of each
// pixel's mean luminance relative to that mean, the median over the image.
#pragma once

#include <vector>

#include "core/image.h"

namespace vsl {

class RunningMean {
 public:
  void reset(int width, int height);
  void add(const Image& img);  // must match the size of the last reset
  int count() const { return n_; }
  bool matches(int width, int height) const { return width == w_ && height == h_; }
  Image mean() const;
  // Relative standard error of the mean; needs four or more images (else -1).
  // Computed once per add(): the panel asks every frame.
  double relative_error() const { return error_; }

 private:
  double estimate() const;
  int w_ = 0, h_ = 0, n_ = 0;
  double error_ = -1.0;
  std::vector<double> sum_;     // RGB per pixel
  std::vector<double> lum_sq_;  // luminance squared, per pixel
};

}  // namespace vsl
