#include "core/image.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"

namespace vsl {
namespace {

TEST(Image, IsZeroFilledRowMajorRgba) {
  Image img(3, 2);
  EXPECT_EQ(img.rgba.size(), 3u * 2u * 4u);
  for (float v : img.rgba) EXPECT_EQ(v, 0.0f);
  EXPECT_EQ(img.at(0, 0), img.rgba.data());
  EXPECT_EQ(img.at(2, 0), img.rgba.data() + 8);
  EXPECT_EQ(img.at(0, 1), img.rgba.data() + 12);
  EXPECT_TRUE(img.valid());
  EXPECT_FALSE(Image().valid());
  EXPECT_THROW(Image(-1, 2), Error);
}

TEST(Image, CountsNonFiniteColourButNotAlpha) {
  Image img(2, 2);
  EXPECT_EQ(img.count_nonfinite(), 0u);
  img.at(0, 0)[0] = std::numeric_limits<float>::quiet_NaN();
  img.at(1, 0)[1] = std::numeric_limits<float>::infinity();
  img.at(1, 1)[2] = -std::numeric_limits<float>::infinity();
  img.at(0, 1)[2] = std::numeric_limits<float>::max();  // large but finite
  img.at(0, 1)[3] = std::numeric_limits<float>::quiet_NaN();  // alpha
  EXPECT_EQ(img.count_nonfinite(), 3u);
}

}  // namespace
}  // namespace vsl
