// vsl compare as a user meets it: the printed metrics, the JSON and the error
// image, --fail-above's exit status 4, and one-line errors for bad input.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "core/metrics.h"
#include "core/temp_dir.h"
#include "support/process.h"

using vsl::test::expect_one_line_error;
using vsl::test::run_vsl;

namespace {

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // 2x1: differences 1, 0, 0 | 0, 0, 1 (the values of Metrics.HandComputedTwoPixels).
    vsl::Image img(2, 1), ref(2, 1);
    const float x[6] = {2, 1, 0, 0, 0, 1}, r[6] = {1, 1, 0, 0, 0, 0};
    for (int p = 0; p < 2; ++p)
      for (int c = 0; c < 3; ++c) {
        img.rgba[p * 4 + c] = x[p * 3 + c];
        ref.rgba[p * 4 + c] = r[p * 3 + c];
      }
    vsl::write_exr(image_, img);
    vsl::write_exr(ref_, ref);
  }
  std::string pair() const { return image_ + " " + ref_; }
  vsl::test::TempDir dir_;
  std::string image_ = dir_ / "img.exr", ref_ = dir_ / "ref.exr";
};

TEST_F(CompareCli, PrintsAndWritesEveryMetric) {
  const std::string json = dir_ / "m.json";
  const auto r = run_vsl("compare " + pair() + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const std::string& name : vsl::metric_names())
    EXPECT_NE(r.output.find(name + " "), std::string::npos) << name << " in " << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), long(vsl::metric_names().size())) << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const std::string& name : vsl::metric_names()) EXPECT_TRUE(j.contains(name)) << name;
  EXPECT_NEAR(j["rmse"].get<double>(), std::sqrt(2.0 / 6.0), 1e-12);
  EXPECT_NEAR(j["relmse"].get<double>(), (1.0 / 1.01 + 100.0) / 6.0, 1e-12);
  EXPECT_NEAR(j["smape"].get<double>(), (1.0 / 3.0 + 1.0) / 6.0, 1e-12);
  EXPECT_NEAR(j["mae"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(j["luminance_ratio"].get<double>(), (0.2126 * 2 + 0.7152 + 0.0722) / (0.2126 + 0.7152), 1e-12);
  EXPECT_EQ(j["fraction_over"].get<double>(), 1.0);
  EXPECT_EQ(j["nonfinite"].get<int>(), 0);
  EXPECT_EQ(j["pixels"].get<int>(), 2);
  EXPECT_EQ(j["threshold"].get<double>(), 0.01);
  EXPECT_EQ(j["image"].get<std::string>(), image_);
  EXPECT_EQ(j["reference"].get<std::string>(), ref_);
  // --threshold moves fraction_over; no temporaries are left behind.
  ASSERT_EQ(run_vsl("compare " + pair() + " --threshold 1 --json " + json).status, 0);
  std::ifstream in2(json);
  EXPECT_EQ(nlohmann::json::parse(in2)["fraction_over"].get<double>(), 0.5);
  EXPECT_EQ(dir_.entries().size(), 3u);
}

TEST_F(CompareCli, WritesTheErrorImage) {
  const std::string err = dir_ / "err.exr";
  const auto r = run_vsl("compare " + pair() + " --error-image " + err);
  ASSERT_EQ(r.status, 0) << r.output;
  const vsl::Image e = vsl::read_exr(err);
  ASSERT_EQ(e.width, 2);
  ASSERT_EQ(e.height, 1);
  const float want[6] = {float(1.0 / 1.01), 0, 0, 0, 0, 100.0f};
  for (int p = 0; p < 2; ++p)
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(e.at(p, 0)[c], want[p * 3 + c]) << p << " " << c;
}

// The PNG's size from its IHDR chunk (bytes 16-23, big-endian).
std::pair<int, int> png_size(const std::string& path) {
  const std::string b = vsl::test::read_bytes(path);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](int at) {
    return int((unsigned char)b[at]) << 24 | int((unsigned char)b[at + 1]) << 16 | int((unsigned char)b[at + 2]) << 8 |
           int((unsigned char)b[at + 3]);
  };
  return {be(16), be(20)};
}

TEST_F(CompareCli, WritesTheDifferencePicture) {
  // Its colours are tested in FalseColour.*; here the command writes it,
  // refuses a bad range or a clash of outputs, and never clobbers on failure.
  const std::string png = dir_ / "diff.png";
  auto r = run_vsl("compare " + pair() + " --diff-png " + png + " --diff-range 0.25");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(png_size(png), (std::pair<int, int>{2, 1}));
  const std::string before = vsl::test::read_bytes(png);
  expect_one_line_error(run_vsl("compare " + pair() + " --diff-png " + png + " --diff-range 0"), "--diff-range");
  expect_one_line_error(run_vsl("compare " + pair() + " --diff-png " + png + " --json " + png),
                        "--json and --diff-png name the same file");
  expect_one_line_error(run_vsl("compare " + pair() + " --diff-png " + png + " --error-image " + png),
                        "--error-image and --diff-png name the same file");
  expect_one_line_error(run_vsl("compare " + pair() + " --diff-png /nonexistent-dir/d.png"), "/nonexistent-dir/d.png");
  expect_one_line_error(run_vsl("compare " + image_ + " " + dir_ / "missing.exr" + " --diff-png " + png), "missing.exr");
  EXPECT_EQ(vsl::test::read_bytes(png), before);
  EXPECT_EQ(dir_.entries().size(), 3u);  // img, ref, diff: no temporaries left
  // Only compare takes it.
  expect_one_line_error(run_vsl("render cornell --diff-png " + png), "--diff-png");
}

TEST_F(CompareCli, FailAboveExitsWithFour) {
  // rmse = 0.577, relmse = 16.8.
  auto r = run_vsl("compare " + pair() + " --fail-above rmse=0.5");
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("rmse"), std::string::npos);
  EXPECT_NE(r.output.find("is above 0.5"), std::string::npos) << r.output;
  r = run_vsl("compare " + pair() + " --fail-above rmse=0.6 --fail-above relmse=17 --fail-above nonfinite=0");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("is above"), std::string::npos) << r.output;
  // Any one exceeded limit fails; the outputs are still written first.
  const std::string json = dir_ / "m.json";
  r = run_vsl("compare " + pair() + " --fail-above rmse=0.6 --fail-above relmse=16 --json " + json);
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_TRUE(std::filesystem::exists(json));
  // Equal is not above.
  EXPECT_EQ(run_vsl("compare " + pair() + " --fail-above fraction_over=1").status, 0);
}

TEST_F(CompareCli, BadFailAboveIsRefused) {
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above rmse"), "expected METRIC=VALUE");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above =1"), "expected METRIC=VALUE");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above rmse="), "expected METRIC=VALUE");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above psnr=30"), "unknown metric 'psnr'");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above rmse=abc"), "--fail-above rmse: expected a finite number");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above rmse=nan"), "expected a finite number");
  expect_one_line_error(run_vsl("compare " + pair() + " --fail-above"), "--fail-above: missing value");
  expect_one_line_error(run_vsl("compare " + pair() + " --threshold -1"), "--threshold");
}

TEST_F(CompareCli, SizeMismatchNamesBothFiles) {
  const std::string big = dir_ / "big.exr";
  vsl::write_exr(big, vsl::Image(3, 2));
  expect_one_line_error(run_vsl("compare " + image_ + " " + big), "size mismatch: '" + image_ + "' is 2x1 but reference '" + big + "' is 3x2");
}

TEST_F(CompareCli, MissingOrUnreadableFiles) {
  const std::string missing = dir_ / "missing.exr";
  expect_one_line_error(run_vsl("compare " + missing + " " + ref_), missing);
  expect_one_line_error(run_vsl("compare " + image_ + " " + missing), missing);
  const std::string text = dir_ / "text.exr";
  vsl::test::write_bytes(text, "not an exr");
  expect_one_line_error(run_vsl("compare " + image_ + " " + text), text + ": not an OpenEXR file");
  expect_one_line_error(run_vsl("compare " + image_), "expected IMAGE and REFERENCE");
  expect_one_line_error(run_vsl("compare " + pair() + " " + ref_), "unexpected argument");
  expect_one_line_error(run_vsl("compare " + pair() + " --json /nonexistent-dir/m.json"), "/nonexistent-dir/m.json");
  expect_one_line_error(run_vsl("compare " + pair() + " --error-image /nonexistent-dir/e.exr"), "/nonexistent-dir/e.exr");
}

TEST_F(CompareCli, NonFinitePixels) {
  vsl::Image bad(2, 1);
  bad.rgba[1] = std::numeric_limits<float>::quiet_NaN();  // pixel 0; pixel 1 is (0, 0, 1)
  bad.rgba[6] = 1.0f;
  const std::string nan_exr = dir_ / "nan.exr";
  vsl::write_exr(nan_exr, bad);
  // In the reference: refused.
  expect_one_line_error(run_vsl("compare " + image_ + " " + nan_exr), nan_exr + ": reference has 1 non-finite");
  // In the image: counted, left out of the rest, and usable as a limit.
  const std::string json = dir_ / "m.json";
  auto r = run_vsl("compare " + nan_exr + " " + ref_ + " --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["nonfinite"].get<int>(), 1);
  EXPECT_EQ(j["pixels"].get<int>(), 2);
  EXPECT_NEAR(j["rmse"].get<double>(), std::sqrt(1.0 / 3.0), 1e-12);  // pixel 1 alone: (0, 0, 1) against (0, 0, 0)
  r = run_vsl("compare " + nan_exr + " " + ref_ + " --fail-above nonfinite=0");
  EXPECT_EQ(r.status, 4) << r.output;
}

TEST_F(CompareCli, Help) {
  for (const char* args : {"compare --help", "help compare"}) {
    const auto r = run_vsl(args);
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("--fail-above"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--error-image"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--diff-png"), std::string::npos) << r.output;
  }
  EXPECT_NE(run_vsl("--help").output.find("compare"), std::string::npos);
}

}  // namespace
