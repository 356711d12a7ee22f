#include "core/false_colour.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace vsl {

namespace {

double luminance(const float* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

}  // namespace

std::array<std::uint8_t, 3> diverging_colour(float t) {
  if (!std::isfinite(t)) return {0, 0, 0};
  t = std::clamp(t, -1.0f, 1.0f);
  // sRGB end colours; each half runs linearly from white to its end.
  constexpr float kBlue[3] = {59.0f, 76.0f, 192.0f}, kRed[3] = {180.0f, 4.0f, 38.0f};
  const float* end = t < 0.0f ? kBlue : kRed;
  const float a = std::fabs(t);
  std::array<std::uint8_t, 3> c{};
  for (int i = 0; i < 3; ++i) c[i] = std::uint8_t(std::lround(255.0f + a * (end[i] - 255.0f)));
  return c;
}

std::vector<float> relative_luminance_difference(const Image& img, const Image& ref) {
  if (img.width != ref.width || img.height != ref.height)
    fail("cannot difference a ", img.width, "x", img.height, " image against a ", ref.width, "x", ref.height,
         " reference");
  std::vector<float> d(std::size_t(img.width) * img.height);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const float* x = &img.rgba[4 * i];
    const float* r = &ref.rgba[4 * i];
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
      d[i] = NAN;
      continue;
    }
    const double lr = luminance(r);
    d[i] = float((luminance(x) - lr) / std::sqrt(lr * lr + 0.01));
  }
  return d;
}

std::vector<std::uint8_t> difference_picture(const Image& img, const Image& ref, float range) {
  if (!(range > 0.0f) || !std::isfinite(range)) fail("the difference picture's range must be positive, not ", range);
  const std::vector<float> d = relative_luminance_difference(img, ref);
  std::vector<std::uint8_t> rgb(d.size() * 3);
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto c = diverging_colour(d[i] / range);
    std::copy(c.begin(), c.end(), rgb.begin() + std::ptrdiff_t(3 * i));
  }
  return rgb;
}

}  // namespace vsl
