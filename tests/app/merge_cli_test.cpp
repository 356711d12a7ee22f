// Renders made in parts (issue 16): --crop tiles join into exactly the
// whole render, --passes ranges average into the whole run, and vsl merge
// refuses what does not join, with one line and no output written.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/image.h"
#include "core/temp_dir.h"
#include "support/process.h"

using vsl::test::expect_one_line_error;
using vsl::test::run_vsl;

namespace {

const char* const kVsl = "cornell-glossy --res 48x36 --lights 1000 --cols 60 --rows 60 --quiet";

std::string attribute(const vsl::Metadata& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return v;
  return "";
}

// RGB equal bit for bit.
bool same_bits(const vsl::Image& a, const vsl::Image& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3 && std::memcmp(&a.rgba[i], &b.rgba[i], sizeof(float)) != 0) return false;
  return true;
}

// The largest relative difference over RGB (absolute below 1e-6).
double max_relative(const vsl::Image& a, const vsl::Image& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = std::abs(double(a.rgba[i]) - b.rgba[i]);
    m = std::max(m, d / std::max(1e-6, std::abs(double(b.rgba[i]))));
  }
  return m;
}

class MergeCli : public ::testing::Test {
 protected:
  std::string render(const std::string& settings, const std::string& extra, const std::string& name) {
    const std::string out = dir_ / name;
    const auto r = run_vsl("render " + settings + " " + extra + " -o " + out);
    EXPECT_EQ(r.status, 0) << extra << "\n" << r.output;
    return out;
  }
  vsl::test::RunResult merge(const std::string& out, const std::vector<std::string>& parts) {
    std::string cmd = "merge " + out;
    for (const std::string& p : parts) cmd += " " + p;
    return run_vsl(cmd);
  }
  // Uneven tiles: 0.37 x 48 = 17.76 -> pixel 18, 0.61 x 36 = 21.96 -> 22.
  std::vector<std::string> tiles(const std::string& settings, const std::string& extra = "") {
    std::vector<std::string> out;
    const char* crops[] = {"0,0.37,0,0.61", "0.37,1,0,0.61", "0,0.37,0.61,1", "0.37,1,0.61,1"};
    for (int i = 0; i < 4; ++i)
      out.push_back(render(settings, extra + " --crop " + crops[i], "tile" + std::to_string(i) + ".exr"));
    return out;
  }
  vsl::test::TempDir dir_;
};

TEST_F(MergeCli, ManyLightTilesJoinBitForBit) {
  const std::string whole = render(kVsl, "", "whole.exr");
  const std::vector<std::string> parts = tiles(kVsl);
  // A tile is its data window inside the whole display window.
  vsl::Metadata meta;
  vsl::ImageWindow w;
  const vsl::Image t1 = vsl::read_exr(parts[1], &meta, &w);
  EXPECT_EQ(w.x, 18);
  EXPECT_EQ(w.y, 0);
  EXPECT_EQ(t1.width, 30);
  EXPECT_EQ(t1.height, 22);
  EXPECT_EQ(w.full_width, 48);
  EXPECT_EQ(w.full_height, 36);
  EXPECT_NE(attribute(meta, "vsl:settings").find("method vsl"), std::string::npos);
  const auto r = merge(dir_ / "merged.exr", parts);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 tiles x 1 pass ranges"), std::string::npos) << r.output;
  EXPECT_TRUE(same_bits(vsl::read_exr(dir_ / "merged.exr"), vsl::read_exr(whole)));
}

// Every image-space path: the direct renderer's compute shading, the
// many-light compute pass, the GPU rows, an environment's background, the
// progressive VSL's passes and the path tracer.
TEST_F(MergeCli, EveryMethodsTilesJoinBitForBit) {
  const std::string cases[] = {
      "cornell-glossy --res 40x30 --method direct --quiet",
      "cornell-glossy --res 40x30 --method vpl-clamped --spp 2 --lights 500 --cols 40 --rows 40 "
      "--columns-pass compute --quiet",
      "cornell-glossy --res 40x30 --lights 500 --cols 40 --rows 40 --rows-on gpu --quiet",
      "tableau --res 40x30 --sky 0.3,0.4,0.5 --lights 500 --cols 40 --rows 40 --quiet",
      "cornell-glossy --res 40x30 --method vsl-progressive --spp 2 --lights 500 --cols 40 --rows 40 --quiet",
      "cornell-glossy --res 40x30 --method pt --spp 2 --quiet",
  };
  for (const std::string& s : cases) {
    const std::string whole = render(s, "", "whole.exr");
    const std::vector<std::string> parts = {render(s, "--crop 0,1,0,0.5", "top.exr"),
                                            render(s, "--crop 0,1,0.5,1", "bottom.exr")};
    const auto r = merge(dir_ / "merged.exr", parts);
    ASSERT_EQ(r.status, 0) << s << "\n" << r.output;
    EXPECT_TRUE(same_bits(vsl::read_exr(dir_ / "merged.exr"), vsl::read_exr(whole))) << s;
  }
}

// Pass ranges: the mean of their means weighted by passes, which is the
// whole run's mean up to float rounding (each part rounds its mean once).
TEST_F(MergeCli, PassRangesAverageIntoTheRun) {
  const std::string pt = "cornell-glossy --res 40x30 --method pt --spp 6 --quiet";
  const std::string whole = render(pt, "", "whole.exr");
  const std::vector<std::string> parts = {render(pt, "--passes 0:1", "a.exr"), render(pt, "--passes 1:4", "b.exr"),
                                          render(pt, "--passes 4:6", "c.exr")};
  vsl::Metadata meta;
  vsl::read_exr(parts[1], &meta);
  EXPECT_EQ(attribute(meta, "vsl:passFirst"), "1");
  EXPECT_EQ(attribute(meta, "vsl:passes"), "3");
  ASSERT_EQ(merge(dir_ / "merged.exr", parts).status, 0);
  const vsl::Image merged = vsl::read_exr(dir_ / "merged.exr", &meta);
  EXPECT_EQ(attribute(meta, "vsl:passes"), "6");
  EXPECT_LT(max_relative(merged, vsl::read_exr(whole)), 1e-6);
  // And the ranges are not the same passes: one range alone differs.
  EXPECT_GT(max_relative(vsl::read_exr(parts[0]), vsl::read_exr(whole)), 1e-2);

  // Progressive VSL, tiles and ranges at once.
  const std::string pv = "cornell-glossy --res 40x30 --method vsl-progressive --spp 3 --lights 500 --cols 40 "
                         "--rows 40 --quiet";
  const std::string whole_pv = render(pv, "", "whole-pv.exr");
  const std::vector<std::string> pv_parts = {
      render(pv, "--passes 0:1 --crop 0,0.5,0,1", "l0.exr"), render(pv, "--passes 1:3 --crop 0,0.5,0,1", "l1.exr"),
      render(pv, "--passes 0:1 --crop 0.5,1,0,1", "r0.exr"), render(pv, "--passes 1:3 --crop 0.5,1,0,1", "r1.exr")};
  const auto r = merge(dir_ / "merged-pv.exr", pv_parts);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("2 tiles x 2 pass ranges"), std::string::npos) << r.output;
  EXPECT_LT(max_relative(vsl::read_exr(dir_ / "merged-pv.exr"), vsl::read_exr(whole_pv)), 1e-6);
}

TEST_F(MergeCli, RefusesWhatDoesNotJoinAndKeepsTheOutput) {
  const std::string pt = "cornell-glossy --res 32x24 --method pt --spp 4 --quiet";
  const std::string a = render(pt, "--crop 0,0.5,0,1 --passes 0:2", "a.exr");
  const std::string b = render(pt, "--crop 0,0.5,0,1 --passes 1:4", "b.exr");
  const std::string c = render(pt, "--crop 0.5,1,0,1 --passes 0:2", "c.exr");
  const std::string d = render(pt, "--crop 0.5,1,0,1 --passes 2:4", "d.exr");
  const std::string e = render(pt, "--crop 0,0.5,0,1 --passes 2:4", "e.exr");
  const std::string seed = render(pt, "--crop 0.5,1,0,1 --passes 0:2 --seed 7", "seed.exr");
  const std::string hall = render("hall --res 32x24 --method pt --spp 4 --quiet", "--crop 0.5,1,0,1 --passes 0:2",
                                  "hall.exr");
  const std::string wide = render(pt, "--crop 0.4,1,0,1 --passes 0:2", "wide.exr");
  const std::string plain = dir_ / "plain.exr";
  vsl::write_exr(plain, vsl::Image(32, 24));
  const std::string out = dir_ / "out.exr";
  { std::ofstream(out) << "keep me"; }

  expect_one_line_error(merge(out, {a, b, c, d}), "overlap");
  expect_one_line_error(merge(out, {a, e}), "no part covers pixel 16,0");
  expect_one_line_error(merge(out, {a, e, c}), "other pass ranges");
  expect_one_line_error(merge(out, {a, e, seed}), "seed 7 against 1");
  expect_one_line_error(merge(out, {a, e, hall}), "scene 'hall'");
  expect_one_line_error(merge(out, {a, e, wide, d}), "overlaps");
  expect_one_line_error(merge(out, {plain, a}), "not a vsl render");
  expect_one_line_error(merge(a, {a, e, c, d}), "is also a part");
  expect_one_line_error(run_vsl("merge " + out), "at least one PART");
  expect_one_line_error(merge(out, {a, dir_ / "missing.exr"}), "missing.exr");
  std::ifstream in(out);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "keep me");
  // And the right parts do join.
  EXPECT_EQ(merge(out, {a, e, c, d}).status, 0);
}

TEST_F(MergeCli, BadCropAndPassesAreRefused) {
  const std::string base = "render cornell-glossy --res 64x48 --quiet -o " + (dir_ / "x.exr");
  expect_one_line_error(run_vsl(base + " --crop 0.5,0.2,0,1"), "X0 < X1");
  expect_one_line_error(run_vsl(base + " --crop 0,1,0"), "expected X0,X1,Y0,Y1");
  expect_one_line_error(run_vsl(base + " --crop 0,1,0,1,0"), "expected X0,X1,Y0,Y1");
  expect_one_line_error(run_vsl(base + " --crop 0,1.5,0,1"), "--crop");
  // ceil(0.001 x 64) = ceil(0.002 x 64) = 1: no pixel.
  expect_one_line_error(run_vsl(base + " --crop 0.001,0.002,0,1"), "holds no pixel");
  expect_one_line_error(run_vsl(base + " --method pt --spp 8 --passes 3:2"), "A < B");
  expect_one_line_error(run_vsl(base + " --method pt --spp 8 --passes 0:9"), "past --spp 8");
  expect_one_line_error(run_vsl(base + " --method pt --spp 8 --passes 4"), "expected A:B");
  expect_one_line_error(run_vsl(base + " --passes 0:1"), "renders in one pass");
  expect_one_line_error(run_vsl(base + " --budget 5 --crop 0,0.5,0,1"), "--budget plans a whole render");
  expect_one_line_error(run_vsl("view cornell-glossy --frames 1 --crop 0,0.5,0,1"), "not the viewer");
  // Nor the flags of a render to files: the viewer would ignore them.
  for (const char* f : {"-o x.exr", "--png x.png", "--spp 4", "--time-limit 3", "--checkpoint 2", "--check"})
    expect_one_line_error(run_vsl(std::string("view cornell-glossy --frames 1 ") + f), "not the viewer");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.exr"));
}

}  // namespace
