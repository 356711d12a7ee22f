// The bias picture of vsl compare --diff-png: its colour map and the
// difference it maps, against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/false_colour.h"
#include "core/image.h"

namespace vsl {
namespace {

TEST(FalseColour, DivergingEndsAndMiddle) {
  using C = std::array<std::uint8_t, 3>;
  EXPECT_EQ(diverging_colour(0.0f), (C{255, 255, 255}));
  EXPECT_EQ(diverging_colour(1.0f), (C{180, 4, 38}));
  EXPECT_EQ(diverging_colour(-1.0f), (C{59, 76, 192}));
  // Clamped past the ends; not finite is black.
  EXPECT_EQ(diverging_colour(7.0f), diverging_colour(1.0f));
  EXPECT_EQ(diverging_colour(-7.0f), diverging_colour(-1.0f));
  EXPECT_EQ(diverging_colour(NAN), (C{0, 0, 0}));
  EXPECT_EQ(diverging_colour(INFINITY), (C{0, 0, 0}));
}

TEST(FalseColour, DivergingIsMonotoneOnEachSide) {
  // Away from white every channel moves steadily towards its end: a larger
  // |t| never looks weaker.
  for (int side : {-1, 1}) {
    auto prev = diverging_colour(0.0f);
    for (int i = 1; i <= 100; ++i) {
      const auto c = diverging_colour(side * i / 100.0f);
      for (int k = 0; k < 3; ++k) EXPECT_LE(c[k], prev[k]) << side << " " << i << " " << k;
      prev = c;
    }
  }
  // Red is the brighter side, blue the darker: red keeps its red channel.
  EXPECT_GT(diverging_colour(0.5f)[0], diverging_colour(0.5f)[2]);
  EXPECT_GT(diverging_colour(-0.5f)[2], diverging_colour(-0.5f)[0]);
}

Image grey(int w, int h, float v) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i] = img.rgba[i + 1] = img.rgba[i + 2] = v;
  return img;
}

TEST(FalseColour, RelativeLuminanceDifferenceByHand) {
  Image img = grey(3, 1, 2.0f), ref = grey(3, 1, 1.0f);
  img.rgba[4] = img.rgba[5] = img.rgba[6] = 1.0f;  // pixel 1 equal
  img.rgba[8] = NAN;                                // pixel 2 not finite
  const auto d = relative_luminance_difference(img, ref);
  ASSERT_EQ(d.size(), 3u);
  // Luminance weights sum to 1, so a grey pixel's luminance is its value.
  EXPECT_NEAR(d[0], 1.0 / std::sqrt(1.01), 1e-6);
  EXPECT_EQ(d[1], 0.0f);
  EXPECT_TRUE(std::isnan(d[2]));
  // A black reference: the 0.01 keeps it finite, as in relMSE.
  EXPECT_NEAR(relative_luminance_difference(grey(1, 1, 0.05f), grey(1, 1, 0.0f))[0], 0.5, 1e-6);
  EXPECT_THROW(relative_luminance_difference(grey(2, 1, 1), grey(1, 2, 1)), Error);
}

TEST(FalseColour, PictureScalesByRange) {
  // A difference of 0.25 at range 0.5 is the map's colour at 0.5.
  const float r = 1.0f, x = r + 0.25f * std::sqrt(r * r + 0.01f);
  const auto rgb = difference_picture(grey(1, 1, x), grey(1, 1, r), 0.5f);
  const auto want = diverging_colour(0.5f);
  ASSERT_EQ(rgb.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rgb[k], want[k], 1) << k;
  EXPECT_THROW(difference_picture(grey(1, 1, 1), grey(1, 1, 1), 0.0f), Error);
  EXPECT_THROW(difference_picture(grey(1, 1, 1), grey(1, 1, 1), NAN), Error);
}

}  // namespace
}  // namespace vsl
