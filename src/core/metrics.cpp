#include "core/metrics.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace vsl {

namespace {

constexpr double kLuma[3] = {0.2126, 0.7152, 0.0722};  // Rec. 709 / sRGB primaries

void check_pair(const Image& img, const Image& ref) {
  if (!img.valid()) fail("image is empty or malformed (", img.width, "x", img.height, ")");
  if (!ref.valid()) fail("reference is empty or malformed (", ref.width, "x", ref.height, ")");
  if (img.width != ref.width || img.height != ref.height)
    fail("image is ", img.width, "x", img.height, " but reference is ", ref.width, "x", ref.height);
  if (const std::size_t n = ref.count_nonfinite(); n > 0)
    fail("reference has ", n, " non-finite values (NaN or Inf)");
}

double rel_se(double x, double r) { return (x - r) * (x - r) / (r * r + kRelEpsilon); }

}  // namespace

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = {"rmse",          "relmse",    "smape",  "mae",
                                                 "luminance_ratio", "fraction_over", "nonfinite", "pixels"};
  return names;
}

std::vector<std::pair<std::string, double>> metric_values(const Metrics& m) {
  return {{"rmse", m.rmse},
          {"relmse", m.relmse},
          {"smape", m.smape},
          {"mae", m.mae},
          {"luminance_ratio", m.luminance_ratio},
          {"fraction_over", m.fraction_over},
          {"nonfinite", double(m.nonfinite)},
          {"pixels", double(m.pixels)}};
}

Metrics compare_images(const Image& img, const Image& ref, double threshold) {
  check_pair(img, ref);
  Metrics m;
  m.pixels = std::uint64_t(img.width) * std::uint64_t(img.height);
  // Row sums first, then the total: keeps the rounding of long sums small.
  double se = 0.0, rel = 0.0, sm = 0.0, ae = 0.0, lum_x = 0.0, lum_r = 0.0;
  std::uint64_t over = 0, finite = 0;
  for (int y = 0; y < img.height; ++y) {
    double row_se = 0.0, row_rel = 0.0, row_sm = 0.0, row_ae = 0.0, row_lx = 0.0, row_lr = 0.0;
    for (int xi = 0; xi < img.width; ++xi) {
      const float* px = img.at(xi, y);
      const float* pr = ref.at(xi, y);
      if (!std::isfinite(px[0]) || !std::isfinite(px[1]) || !std::isfinite(px[2])) {
        m.nonfinite++;
        continue;
      }
      finite++;
      double pixel_rel = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double x = px[c], r = pr[c], d = x - r;
        row_se += d * d;
        const double e = rel_se(x, r);
        row_rel += e;
        pixel_rel += e;
        const double den = std::abs(x) + std::abs(r);
        if (den > 0.0) row_sm += std::abs(d) / den;
        row_ae += std::abs(d);
        row_lx += kLuma[c] * x;
        row_lr += kLuma[c] * r;
      }
      if (pixel_rel / 3.0 > threshold) over++;
    }
    se += row_se;
    rel += row_rel;
    sm += row_sm;
    ae += row_ae;
    lum_x += row_lx;
    lum_r += row_lr;
  }
  if (finite == 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.rmse = m.relmse = m.smape = m.mae = m.luminance_ratio = m.fraction_over = nan;
    return m;
  }
  const double values = 3.0 * double(finite);
  m.rmse = std::sqrt(se / values);
  m.relmse = rel / values;
  m.smape = sm / values;
  m.mae = ae / values;
  // The means share the pixel count, so the ratio of sums is the ratio of means.
  m.luminance_ratio = lum_r != 0.0 ? lum_x / lum_r
                      : lum_x == 0.0 ? 1.0
                                     : std::copysign(std::numeric_limits<double>::infinity(), lum_x);
  m.fraction_over = double(over) / double(finite);
  return m;
}

Image relative_error_image(const Image& img, const Image& ref) {
  check_pair(img, ref);
  Image out(img.width, img.height);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) out.rgba[i + c] = float(rel_se(img.rgba[i + c], ref.rgba[i + c]));
    out.rgba[i + 3] = 1.0f;
  }
  return out;
}

}  // namespace vsl
