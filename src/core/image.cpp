#include "core/image.h"

#include <cmath>

#include "core/error.h"

namespace vsl {

Image::Image(int w, int h) : width(w), height(h) {
  if (w < 0 || h < 0) vsl::fail("invalid image size ", w, "x", h);
  rgba.assign(std::size_t(w) * std::size_t(h) * 4, 0.0f);
}

bool Image::valid() const {
  return width > 0 && height > 0 && rgba.size() == std::size_t(width) * std::size_t(height) * 4;
}

std::size_t Image::count_nonfinite() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 4 <= rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) n += !std::isfinite(rgba[i + c]);
  return n;
}

}  // namespace vsl
