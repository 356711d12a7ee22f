// Whole-image statistics the render tests compare: means over R, G, B and of
// Rec. 709 luminance, and the largest channel value.
#pragma once

#include <algorithm>

#include "core/image.h"

namespace vsl::test {

inline double mean_rgb(const Image& img) {
  double s = 0.0;
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    if (i % 4 != 3) s += img.rgba[i];
  return s / (3.0 * img.width * img.height);
}

inline double mean_luminance(const Image& img) {
  double s = 0.0;
  for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    s += 0.2126 * img.rgba[i] + 0.7152 * img.rgba[i + 1] + 0.0722 * img.rgba[i + 2];
  return s / (double(img.width) * img.height);
}

inline float max_rgb(const Image& img) {
  float m = 0.0f;
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    if (i % 4 != 3) m = std::max(m, img.rgba[i]);
  return m;
}

}  // namespace vsl::test
