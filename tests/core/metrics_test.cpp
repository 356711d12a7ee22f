// Image metrics (core/metrics.h) against values computed by hand on tiny
// images, and the properties that make them trustworthy: zero on identical
// images, symmetry where it should hold, ranges, and scale behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/image.h"
#include "core/metrics.h"

namespace vsl {
namespace {

Image make(int w, int h, std::initializer_list<float> rgb) {
  Image img(w, h);
  std::size_t p = 0, c = 0;
  for (float v : rgb) {
    img.rgba[p * 4 + c] = v;
    if (++c == 3) { img.rgba[p * 4 + 3] = 1.0f; c = 0; ++p; }
  }
  EXPECT_EQ(p, std::size_t(w) * h);
  return img;
}

Image scaled(const Image& img, float k) {
  Image out = img;
  for (std::size_t i = 0; i < out.rgba.size(); ++i)
    if (i % 4 != 3) out.rgba[i] *= k;
  return out;
}

// A deterministic image with positive, negative and zero values.
Image pattern(int w, int h, unsigned seed) {
  Image img(w, h);
  unsigned s = seed;
  for (std::size_t i = 0; i < img.rgba.size(); ++i) {
    s = s * 1664525u + 1013904223u;
    const float u = float(s >> 8) / float(1u << 24);
    img.rgba[i] = i % 4 == 3 ? 1.0f : (i % 7 == 0 ? 0.0f : (u - 0.2f) * 4.0f);
  }
  return img;
}

TEST(Metrics, HandComputedTwoPixels) {
  // Differences 1, 0, 0 | 0, 0, 1; pixel 0's blue and pixel 1's red and green are 0 in both.
  const Image img = make(2, 1, {2, 1, 0, 0, 0, 1});
  const Image ref = make(2, 1, {1, 1, 0, 0, 0, 0});
  const Metrics m = compare_images(img, ref);
  EXPECT_EQ(m.pixels, 2u);
  EXPECT_EQ(m.nonfinite, 0u);
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(2.0 / 6.0));
  EXPECT_DOUBLE_EQ(m.mae, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.relmse, (1.0 / 1.01 + 1.0 / 0.01) / 6.0);
  EXPECT_DOUBLE_EQ(m.smape, (1.0 / 3.0 + 1.0) / 6.0);  // both-zero values count as 0
  EXPECT_DOUBLE_EQ(m.luminance_ratio, (0.2126 * 2 + 0.7152 + 0.0722) / (0.2126 + 0.7152));
  // Per-pixel RGB-mean relative squared error: 0.33 and 33.3.
  EXPECT_DOUBLE_EQ(m.fraction_over, 1.0);
  EXPECT_DOUBLE_EQ(compare_images(img, ref, 1.0).fraction_over, 0.5);
  EXPECT_DOUBLE_EQ(compare_images(img, ref, 100.0).fraction_over, 0.0);
  // Strictly above: a pixel exactly at the threshold does not count.
  const double p0 = (1.0 / 1.01) / 3.0;
  EXPECT_DOUBLE_EQ(compare_images(img, ref, p0).fraction_over, 0.5);
}

TEST(Metrics, AlphaIsIgnored) {
  Image img = make(2, 1, {2, 1, 0, 0, 0, 1});
  const Image ref = make(2, 1, {1, 1, 0, 0, 0, 0});
  const Metrics a = compare_images(img, ref);
  img.rgba[3] = 0.0f;
  img.rgba[7] = std::numeric_limits<float>::quiet_NaN();
  const Metrics b = compare_images(img, ref);
  EXPECT_EQ(b.nonfinite, 0u);
  EXPECT_EQ(a.rmse, b.rmse);
  EXPECT_EQ(a.relmse, b.relmse);
  EXPECT_EQ(a.luminance_ratio, b.luminance_ratio);
}

TEST(Metrics, IdenticalImagesHaveNoError) {
  const Image x = pattern(7, 5, 1);
  const Metrics m = compare_images(x, x);
  EXPECT_EQ(m.rmse, 0.0);
  EXPECT_EQ(m.relmse, 0.0);
  EXPECT_EQ(m.smape, 0.0);
  EXPECT_EQ(m.mae, 0.0);
  EXPECT_EQ(m.fraction_over, 0.0);
  EXPECT_DOUBLE_EQ(m.luminance_ratio, 1.0);
  EXPECT_EQ(m.pixels, 35u);
  // Two black images: all of no energy is kept.
  const Image black(3, 2);
  EXPECT_EQ(compare_images(black, black).luminance_ratio, 1.0);
  EXPECT_EQ(compare_images(black, black).smape, 0.0);
}

TEST(Metrics, SymmetryAndRanges) {
  const Image x = pattern(9, 4, 2), r = pattern(9, 4, 3);
  const Metrics xr = compare_images(x, r), rx = compare_images(r, x);
  EXPECT_DOUBLE_EQ(xr.rmse, rx.rmse);
  EXPECT_DOUBLE_EQ(xr.mae, rx.mae);
  EXPECT_DOUBLE_EQ(xr.smape, rx.smape);
  EXPECT_DOUBLE_EQ(xr.luminance_ratio * rx.luminance_ratio, 1.0);
  EXPECT_GT(xr.smape, 0.0);
  EXPECT_LE(xr.smape, 1.0);
  // relMSE is relative to the reference, so it is not symmetric.
  const Image dim = make(1, 1, {1, 1, 1}), bright = make(1, 1, {3, 3, 3});
  EXPECT_DOUBLE_EQ(compare_images(bright, dim).relmse, 4.0 / 1.01);
  EXPECT_DOUBLE_EQ(compare_images(dim, bright).relmse, 4.0 / 9.01);
  // smape reaches 1 exactly when one side is 0 and the other not, and for opposite signs.
  EXPECT_DOUBLE_EQ(compare_images(dim, Image(1, 1)).smape, 1.0);
  EXPECT_DOUBLE_EQ(compare_images(make(1, 1, {-1, -2, -3}), make(1, 1, {1, 2, 3})).smape, 1.0);
}

TEST(Metrics, ScaleBehaviour) {
  const Image r = pattern(6, 6, 4);
  const Metrics twice = compare_images(scaled(r, 2.0f), r);
  EXPECT_DOUBLE_EQ(twice.luminance_ratio, 2.0);
  EXPECT_DOUBLE_EQ(compare_images(scaled(r, 0.5f), r).luminance_ratio, 0.5);
  // smape of 2r against r: |r| / 3|r| = 1/3 where r != 0, 0 where r == 0.
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < r.rgba.size(); ++i) nonzero += i % 4 != 3 && r.rgba[i] != 0.0f;
  ASSERT_GT(nonzero, 0u);
  ASSERT_LT(nonzero, 3u * 36u);
  EXPECT_DOUBLE_EQ(twice.smape, double(nonzero) / (3.0 * 36.0) / 3.0);
  // smape and the luminance ratio are scale-free; rmse and mae scale with the images.
  const Image x = pattern(6, 6, 5);
  const Metrics m = compare_images(x, r), m10 = compare_images(scaled(x, 10.0f), scaled(r, 10.0f));
  EXPECT_NEAR(m10.rmse, 10.0 * m.rmse, 1e-6 * m10.rmse);
  EXPECT_NEAR(m10.mae, 10.0 * m.mae, 1e-6 * m10.mae);
  EXPECT_NEAR(m10.smape, m.smape, 1e-6);
  EXPECT_NEAR(m10.luminance_ratio, m.luminance_ratio, 1e-6);
  // relMSE: a fixed 10 % error on bright pixels costs about 0.01 at any scale
  // (the 0.01 in the denominator fades), while on a black reference the error
  // is absolute, (x / 0.1)^2, and grows as the square of the scale.
  const Image a = make(1, 1, {11, 22, 33}), b = make(1, 1, {10, 20, 30});
  EXPECT_NEAR(compare_images(a, b).relmse, 0.01, 1e-4);
  EXPECT_NEAR(compare_images(scaled(a, 100.0f), scaled(b, 100.0f)).relmse, 0.01, 1e-7);
  EXPECT_LT(compare_images(a, b).relmse, compare_images(scaled(a, 100.0f), scaled(b, 100.0f)).relmse);
  const Image black(1, 1), one = make(1, 1, {1, 1, 1});
  EXPECT_DOUBLE_EQ(compare_images(one, black).relmse, 100.0);
  EXPECT_DOUBLE_EQ(compare_images(scaled(one, 2.0f), black).relmse, 400.0);
}

TEST(Metrics, NonFiniteImagePixelsAreCountedAndLeftOut) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const Image ref = make(4, 1, {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1});
  const Image img = make(4, 1, {2, 1, 1, nan, 1, 1, 1, -inf, 1, 1, 1, 1});
  const Metrics m = compare_images(img, ref);
  EXPECT_EQ(m.pixels, 4u);
  EXPECT_EQ(m.nonfinite, 2u);
  // Over the two finite pixels: one difference of 1 among 6 values.
  EXPECT_DOUBLE_EQ(m.rmse, std::sqrt(1.0 / 6.0));
  EXPECT_DOUBLE_EQ(m.mae, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.relmse, 1.0 / 1.01 / 6.0);
  EXPECT_DOUBLE_EQ(m.smape, 1.0 / 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(m.fraction_over, 0.5);
  EXPECT_NEAR(m.luminance_ratio, (2.0 * 0.2126 + 0.7152 + 0.0722 + 1.0) / 2.0, 1e-12);
  // Nothing finite left: the averages are NaN, not a reassuring 0.
  const Image bad = make(1, 1, {nan, 0, 0});
  const Metrics n = compare_images(bad, make(1, 1, {0, 0, 0}));
  EXPECT_EQ(n.nonfinite, 1u);
  EXPECT_TRUE(std::isnan(n.rmse));
  EXPECT_TRUE(std::isnan(n.relmse));
  EXPECT_TRUE(std::isnan(n.luminance_ratio));
}

std::string error_of(const Image& img, const Image& ref) {
  try {
    compare_images(img, ref);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Metrics, RefusesMismatchAndNonFiniteReference) {
  EXPECT_NE(error_of(Image(2, 1), Image(1, 2)).find("2x1 but reference is 1x2"), std::string::npos);
  EXPECT_NE(error_of(Image(), Image(1, 1)).find("image is empty"), std::string::npos);
  Image ref(2, 2);
  ref.rgba[5] = std::numeric_limits<float>::infinity();
  ref.rgba[10] = std::numeric_limits<float>::quiet_NaN();
  ref.rgba[7] = std::numeric_limits<float>::quiet_NaN();  // alpha: ignored
  EXPECT_NE(error_of(Image(2, 2), ref).find("reference has 2 non-finite values"), std::string::npos);
  EXPECT_THROW(relative_error_image(Image(2, 2), ref), Error);
  EXPECT_THROW(relative_error_image(Image(2, 1), Image(2, 2)), Error);
}

TEST(Metrics, RelativeErrorImage) {
  const Image img = make(2, 1, {2, 1, 0, 0, 0, 1});
  const Image ref = make(2, 1, {1, 1, 0, 0, 0, 0});
  const Image e = relative_error_image(img, ref);
  ASSERT_EQ(e.width, 2);
  ASSERT_EQ(e.height, 1);
  const float want[8] = {float(1.0 / 1.01), 0, 0, 1, 0, 0, float(1.0 / 0.01), 1};
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(e.rgba[i], want[i]) << i;
  // Its mean over RGB is the relMSE.
  double sum = 0.0;
  for (int i = 0; i < 8; ++i) sum += i % 4 == 3 ? 0.0 : e.rgba[i];
  EXPECT_NEAR(sum / 6.0, compare_images(img, ref).relmse, 1e-6);
}

TEST(Metrics, NamesMatchValues) {
  const auto values = metric_values(Metrics{});
  ASSERT_EQ(values.size(), metric_names().size());
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(values[i].first, metric_names()[i]);
}

}  // namespace
}  // namespace vsl
