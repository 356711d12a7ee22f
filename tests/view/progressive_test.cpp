// The viewer's running mean and its convergence estimate: the mean is the
// average; for Gaussian noise of known sigma the estimate matches
// sigma / sqrt(n) / mean within its sampling error; no noise gives 0.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/random.h"
#include "view/progressive.h"
#include "view/script.h"
#include "core/error.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

Image constant(int w, int h, float v) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = (i % 4 == 3) ? 1.0f : v;
  return img;
}

TEST(Progressive, MeanIsTheAverage) {
  Progressive p;
  p.reset(3, 2);
  p.add(constant(3, 2, 1.0f));
  p.add(constant(3, 2, 2.0f));
  p.add(constant(3, 2, 6.0f));
  const Image m = p.mean();
  EXPECT_EQ(p.count(), 3);
  for (std::size_t i = 0; i < m.rgba.size(); ++i) EXPECT_FLOAT_EQ(m.rgba[i], i % 4 == 3 ? 1.0f : 3.0f);
  EXPECT_LT(p.relative_error(), 0.0);  // three images: not yet estimated
  EXPECT_THROW(p.add(constant(2, 2, 1.0f)), Error);
}

TEST(Progressive, RelativeErrorMatchesGaussianNoise) {
  const int W = 64, H = 64, n = 16;
  const float mean = 2.0f, sigma = 0.4f;
  Pcg32 rng(7, 1);
  Progressive p;
  p.reset(W, H);
  for (int k = 0; k < n; ++k) {
    Image img(W, H);
    for (int i = 0; i < W * H; ++i) {
      // Box-Muller; the same noise in R, G, B so luminance carries sigma.
      const float u1 = std::max(rng.uniform(), 1e-7f), u2 = rng.uniform();
      const float g = std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * float(M_PI) * u2);
      for (int c = 0; c < 3; ++c) img.rgba[4 * i + c] = mean + sigma * g;
      img.rgba[4 * i + 3] = 1.0f;
    }
    p.add(img);
  }
  // The median of the sample standard deviation with 15 degrees of freedom
  // is sigma * sqrt(chi2_median(15) / 15) = 0.978 sigma.
  const double expected = 0.978 * sigma / std::sqrt(double(n)) / (mean + 1e-3);
  EXPECT_NEAR(p.relative_error(), expected, 0.03 * expected);
  Progressive q;
  q.reset(4, 4);
  for (int k = 0; k < 5; ++k) q.add(constant(4, 4, 0.5f));
  EXPECT_NEAR(q.relative_error(), 0.0, 1e-6);
}

TEST(Script, ReadsActionsAndNamesTheLineOfAnError) {
  test::TempDir dir;
  const std::string good = dir / "good.txt";
  { std::ofstream(good) << "# a tour\norbit 10 -5\npan 0.1 0.2\nzoom 2\nfly 0 0 1  # forward\nreset\n\nresize 320 200\nrest\nprint\n"; }
  const std::vector<ScriptAction> a = read_script(good);
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a[7].kind, ScriptAction::Kind::Print);
  EXPECT_EQ(a[0].kind, ScriptAction::Kind::Orbit);
  EXPECT_FLOAT_EQ(a[0].v[1], -5.0f);
  EXPECT_EQ(a[3].kind, ScriptAction::Kind::Fly);
  EXPECT_FLOAT_EQ(a[3].v[2], 1.0f);
  EXPECT_EQ(a[5].kind, ScriptAction::Kind::Resize);
  const std::pair<const char*, const char*> bad[] = {
      {"orbit 1\n", "bad.txt:1: 'orbit' takes 2 number(s)"},
      {"rest\nspin 3\n", "bad.txt:2: unknown action 'spin'"},
      {"zoom nan\n", "bad.txt:1: 'nan' is not a finite number"},
      {"zoom 1 2\n", "bad.txt:1: unexpected '2'"},
      {"resize 0 10\n", "bad.txt:1: resize needs sizes"},
  };
  for (const auto& [text, message] : bad) {
    const std::string path = dir / "bad.txt";
    { std::ofstream(path) << text; }
    try {
      read_script(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_script(dir / "missing.txt"), Error);
}

}  // namespace
}  // namespace vsl
