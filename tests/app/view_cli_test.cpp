// `vsl view` under Xvfb on lavapipe: one frame is the headless render of
// the same settings; the mean of several frames is closer to a converged
// render than one frame; a scripted tour with a resize runs clean under
// synchronization validation; bad input gets one-line errors.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "core/metrics.h"
#include "support/process.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

using test::run_view;
using test::run_vsl;

bool have_xvfb() { return test::run_command("command -v xvfb-run >/dev/null 2>&1").status == 0; }

const char* kSettings = "cornell-glossy --res 96x72 --lights 2000 --rows 64 --cols 24";

TEST(ViewCli, OneFrameIsTheHeadlessRender) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: bash tools/setup.sh installs it";
  test::TempDir dir;
  auto v = run_view(std::string(kSettings) + " --frames 1 --quiet --screenshot " + (dir / "view.exr"));
  ASSERT_EQ(v.status, 0) << v.output;
  // The viewer's first batch is pass 0 of a progressive render.
  auto r = run_vsl(std::string("render ") + kSettings + " --method vsl-progressive --quiet -o " + (dir / "render.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Image a = read_exr(dir / "view.exr"), b = read_exr(dir / "render.exr");
  ASSERT_EQ(a.width, 96);
  ASSERT_EQ(a.height, 72);
  EXPECT_TRUE(std::filesystem::exists(dir / "view.png"));
  // The same code, seeds and camera: equal up to float summation order.
  const Metrics m = compare_images(a, b);
  EXPECT_LT(m.relmse, 1e-6);
  EXPECT_NEAR(m.luminance_ratio, 1.0, 1e-4);
  EXPECT_EQ(m.nonfinite, 0u);
}

// The environment in the viewer: a triangle under a sky, the sky behind it.
TEST(ViewCli, EnvironmentFrameIsTheHeadlessRender) {
  ASSERT_TRUE(have_xvfb()) << "xvfb-run is missing: bash tools/setup.sh installs it";
  test::TempDir dir;
  const std::string settings =
      std::string("'") + VSL_TEST_DATA + "/textured.gltf' --res 64x48 --lights 500 --sky 0.3,0.5,0.8 --quiet";
  auto v = run_view(settings + " --frames 1 --screenshot " + (dir / "view.exr"));
  ASSERT_EQ(v.status, 0) << v.output;
  auto r = run_vsl("render " + settings + " --method vsl-progressive -o " + (dir / "render.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Image a = read_exr(dir / "view.exr"), b = read_exr(dir / "render.exr");
  EXPECT_LT(compare_images(a, b).relmse, 1e-6);
  const auto corner = a.at(0, 0);  // the sky, seen directly
  EXPECT_NEAR(corner[0], 0.3f, 1e-4f);
  EXPECT_NEAR(corner[1], 0.5f, 1e-4f);
  EXPECT_NEAR(corner[2], 0.8f, 1e-4f);
}

// The viewer's batches at rest are a progressive render's passes: its mean
// after 6 frames is `vsl render --method vsl-progressive --spp 6` (whose
// convergence tests/render/progressive_test.cpp measures), not one frame.
TEST(ViewCli, AccumulatedFramesAreTheProgressiveRender) {
  ASSERT_TRUE(have_xvfb());
  test::TempDir dir;
  auto v = run_view(std::string(kSettings) + " --frames 6 --quiet --screenshot " + (dir / "mean.exr") + " --stats " +
                    (dir / "view.json"));
  ASSERT_EQ(v.status, 0) << v.output;
  ASSERT_EQ(run_vsl(std::string("render ") + kSettings + " --method vsl-progressive --spp 6 --quiet -o " +
                    (dir / "progressive.exr"))
                .status,
            0);
  ASSERT_EQ(run_vsl(std::string("render ") + kSettings + " --quiet -o " + (dir / "one.exr")).status, 0);
  const Image mean = read_exr(dir / "mean.exr");
  const Metrics same = compare_images(mean, read_exr(dir / "progressive.exr"));
  EXPECT_LT(same.rmse, 1e-6) << "viewer mean against vsl-progressive";
  EXPECT_GT(compare_images(mean, read_exr(dir / "one.exr")).rmse, 1e-3);
  std::ifstream in(dir / "view.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["frames"].get<int>(), 6);
  EXPECT_EQ(j["batches"].get<int>(), 6);
  ASSERT_EQ(j["convergence"].size(), 6u);
  const double err = j["relative_error"].get<double>();
  EXPECT_GT(err, 0.0);
  EXPECT_LT(err, 1.0);
}

// --budget in the viewer: the model chooses once per accumulation, and the
// refinement stops when the budget is spent (the later frames add nothing).
TEST(ViewCli, BudgetChoosesAndStopsRefining) {
  ASSERT_TRUE(have_xvfb());
  test::TempDir dir;
  // Frames outlast the budget whatever the choice: a path-traced frame here
  // takes about 12 ms, so the second left after planning (0.4 to 0.6 s: at a
  // 0.5 s budget a slow machine refused it) holds some 55 to 130 of the 300;
  // a VSL pass takes a fraction of a second. (At 64x48 a frame takes 2 ms,
  // and the frames needed to outlast the budget took over a minute.)
  auto v = run_view("cornell-glossy --res 128x96 --budget 1.5 --frames 300 --quiet --stats " + (dir / "view.json"));
  ASSERT_EQ(v.status, 0) << v.output;
  std::ifstream in(dir / "view.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const std::string chosen = j["budget"]["chosen"].get<std::string>();
  EXPECT_NE(chosen.find("budget: "), std::string::npos) << chosen;
  const int batches = j["batches"].get<int>();
  EXPECT_GE(batches, 1);
  EXPECT_LT(batches, 300);
  // Each batch began within the budget.
  const auto& conv = j["convergence"];
  ASSERT_EQ(int(conv.size()), batches);
  if (batches > 1) {
    EXPECT_LE(conv[batches - 2]["seconds"].get<double>(), 1.5);
  }
}

TEST(ViewCli, PrintedCameraReproducesTheViewWithRender) {
  ASSERT_TRUE(have_xvfb());
  test::TempDir dir;
  // Two moving frames (previews), then at rest: print, and one batch.
  { std::ofstream(dir / "tour.txt") << "orbit 25 8\nzoom 2\nprint\n"; }
  auto v = run_view(std::string(kSettings) + " --frames 3 --quiet --camera-path " + (dir / "tour.txt") +
                    " --screenshot " + (dir / "view.exr"));
  ASSERT_EQ(v.status, 0) << v.output;
  const std::size_t at = v.output.find("vsl render cornell-glossy --look-at ");
  ASSERT_NE(at, std::string::npos) << v.output;
  const std::string line = v.output.substr(at, v.output.find('\n', at) - at);
  const std::string flags = line.substr(std::string("vsl render cornell-glossy ").size());
  auto r = run_vsl(std::string("render ") + kSettings + " " + flags + " --method vsl-progressive --quiet -o " +
                   (dir / "render.exr"));
  ASSERT_EQ(r.status, 0) << line << "\n" << r.output;
  const Metrics moved = compare_images(read_exr(dir / "view.exr"), read_exr(dir / "render.exr"));
  EXPECT_LT(moved.relmse, 1e-5) << line;
  // And the view did move: the scene camera's render differs.
  ASSERT_EQ(run_vsl(std::string("render ") + kSettings + " --quiet -o " + (dir / "home.exr")).status, 0);
  EXPECT_GT(compare_images(read_exr(dir / "home.exr"), read_exr(dir / "render.exr")).relmse, 1e-2);
}

TEST(ViewCli, ScriptedTourWithResizeIsValidationClean) {
  ASSERT_TRUE(have_xvfb());
  test::TempDir dir;
  {
    std::ofstream(dir / "tour.txt") << "orbit 15 5\npan 0.05 0\nzoom 1\nfly 0 0 0.05\nresize 80 64\nrest\nreset\n"
                                       "resize 40 30\nrest\n";
  }
  for (const char* method : {"vsl", "direct", "pt"}) {
    auto v = run_view(std::string("cornell --res 64x48 --lights 500 --rows 16 --cols 8 --area-samples 4 --method ") +
                          method + " --frames 10 --quiet --camera-path " + (dir / "tour.txt") + " --screenshot " +
                          (dir / "tour.png"),
                      "VSL_VALIDATION=sync");
    EXPECT_EQ(v.status, 0) << method << ": " << v.output;
    EXPECT_EQ(v.output.find("validation"), std::string::npos) << v.output;
    const Image img = read_exr(dir / "tour.exr");  // the twin of the .png
    EXPECT_EQ(img.width, 40) << method;
    EXPECT_EQ(img.height, 30) << method;
    EXPECT_EQ(img.count_nonfinite(), 0u);
  }
}

TEST(ViewCli, BadInputGetsAOneLineError) {
  test::TempDir dir;
  {
    std::ofstream(dir / "bad.txt") << "orbit 1 2\ntwirl\n";
  }
  const std::pair<std::string, std::string> cases[] = {
      {"--camera-path " + (dir / "missing.txt"), "missing.txt: cannot open the camera path"},
      {"--camera-path " + (dir / "bad.txt"), "bad.txt:2: unknown action 'twirl'"},
      {"--screenshot " + (dir / "shot.jpg"), "--screenshot: expected a .exr or .png"},
      {"--screenshot " + (dir / "no/such/dir/shot.png"), "cannot write"},
      {"--frames 0", "--frames: 0 is out of range"},
      {"--look-at 1,2,3", "--look-at: expected 6 or 9"},
      {"--look-at 0,0,0,0,0,0", "the eye and the target are the same point"},
  };
  for (const auto& [args, needle] : cases) {
    auto v = run_view("cornell --frames 1 " + args);
    EXPECT_EQ(v.status, 1) << args << ": " << v.output;
    EXPECT_NE(v.output.find("vsl: error: "), std::string::npos) << v.output;
    EXPECT_NE(v.output.find(needle), std::string::npos) << "missing '" << needle << "' in: " << v.output;
  }
  // No display at all: an error that says what to do, not a crash.
  auto v = run_vsl("view cornell --frames 1", "DISPLAY= WAYLAND_DISPLAY=");
  EXPECT_EQ(v.status, 1) << v.output;
  EXPECT_NE(v.output.find("xvfb-run"), std::string::npos) << v.output;
  EXPECT_EQ(std::filesystem::is_empty(dir.path), false);  // bad.txt only: nothing written
}

}  // namespace
}  // namespace vsl
