#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"  // static: unused parts warn
#include <stb/stb_image.h>  // the test target has no stb include dir
#pragma GCC diagnostic pop

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/file_size_limit.h"
#include "core/image.h"
#include "core/temp_dir.h"

namespace vsl {
namespace {

using test::read_bytes;
using test::TempDir;
using test::write_bytes;

// IEC 61966-2-1, written out independently of the code under test.
int analytic_srgb8(double linear) {
  if (!(linear > 0.0)) return 0;
  if (linear > 1.0) linear = 1.0;
  const double v = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return int(std::floor(v * 255.0 + 0.5));
}

TEST(Srgb, MatchesTheAnalyticCurve) {
  for (float x : {0.0f, 1e-6f, 0.001f, 0.0031308f, 0.004f, 0.018f, 0.1f, 0.2140411f, 0.5f, 0.75f, 0.99f, 1.0f})
    EXPECT_EQ(int(to_srgb8(x)), analytic_srgb8(x)) << x;
  EXPECT_EQ(to_srgb8(0.0031308f), 10);  // 12.92 * 0.0031308 * 255 = 10.31
  EXPECT_EQ(to_srgb8(0.5f), 188);       // 0.73536 * 255 = 187.52
  EXPECT_EQ(to_srgb8(1.0f), 255);
}

TEST(Srgb, ClampsOutOfRangeAndNonFinite) {
  EXPECT_EQ(to_srgb8(1.5f), 255);
  EXPECT_EQ(to_srgb8(1e30f), 255);
  EXPECT_EQ(to_srgb8(std::numeric_limits<float>::infinity()), 255);
  EXPECT_EQ(to_srgb8(-0.5f), 0);
  EXPECT_EQ(to_srgb8(-std::numeric_limits<float>::infinity()), 0);
  EXPECT_EQ(to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(Srgb, IsMonotoneAndReachesEveryCode) {
  std::vector<bool> seen(256, false);
  int prev = 0;
  for (int i = 0; i <= 100000; ++i) {
    const int v = to_srgb8(float(i) / 100000.0f);
    ASSERT_GE(v, prev) << i;
    seen[v] = true;
    prev = v;
  }
  for (int v = 0; v < 256; ++v) EXPECT_TRUE(seen[v]) << v;
}

TEST(Png, WritesAnRgbPngOfTheRightSizeAndExposure) {
  TempDir dir;
  const std::string path = dir / "out.png";
  Image img(5, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      float* p = img.at(x, y);
      p[0] = 0.05f * float(x);
      p[1] = 0.1f * float(y);
      p[2] = x == 4 && y == 2 ? std::numeric_limits<float>::quiet_NaN() : 0.3f;
      p[3] = 0.0f;  // alpha must not reach the PNG
    }
  const float ev = 1.0f;
  write_png(path, img, ev);

  const std::string bytes = read_bytes(path);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8), 0);

  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 0);
  ASSERT_NE(px, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 5);
  EXPECT_EQ(h, 3);
  EXPECT_EQ(n, 3);
  for (int y = 0; y < h; ++y)  // top row first
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(int(px[(y * w + x) * 3 + c]), analytic_srgb8(double(img.at(x, y)[c]) * std::exp2(ev)))
            << x << "," << y << "," << c;
  stbi_image_free(px);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

TEST(Png, FailedWritesLeaveNoFileAndNeverClobber) {
  TempDir dir;
  const std::string missing = dir / "nope/out.png";
  EXPECT_THROW(write_png(missing, Image(2, 2)), Error);
  EXPECT_TRUE(dir.entries().empty());

  const std::string path = dir / "out.png";
  write_bytes(path, "previous");
  try {
    write_png(path, Image());
    FAIL() << "wrote an empty image";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot write: ", 0), 0u) << e.what();
  }
  Image noise(512, 512);
  for (std::size_t i = 0; i < noise.rgba.size(); ++i) noise.rgba[i] = float((i * 2654435761u) % 1000) / 999.0f;
  {
    test::FileSizeLimit limit(4096);
    EXPECT_THROW(write_png(path, noise), Error);
  }
  EXPECT_EQ(read_bytes(path), "previous");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

}  // namespace
}  // namespace vsl
