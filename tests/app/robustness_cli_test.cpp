// Robustness from the command line (issue 8): the non-finite guard, a lost
// device and a GPU timeout (injected with VSL_FAULT), work too big for the
// device or the machine refused before it starts, and bad numbers in every
// numeric flag; each a one-line error, a nonzero exit, and an existing
// output left exactly as it was.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/process.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

using test::run_vsl;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

// The error is the last line and the only one starting "vsl: error: ".
void expect_error(const test::RunResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 1) << r.output;
  const std::size_t at = r.output.find("vsl: error: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("vsl: error: ", at + 1), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\n', at), r.output.size() - 1) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << "missing '" << needle << "' in: " << r.output;
}

TEST(RobustnessCli, CheckReportsEveryStageClean) {
  test::TempDir dir;
  const std::pair<const char*, std::vector<const char*>> cases[] = {
      {"vsl", {"lights", "rows", "gbuffer", "columns"}},
      {"vpl-clamped", {"lights", "rows", "gbuffer", "columns"}},
      {"direct", {"gbuffer", "shading"}},
      {"pt", {"path_trace"}},
  };
  for (const auto& [method, stages] : cases) {
    const bool many = std::string(method) == "vsl" || std::string(method) == "vpl-clamped";
    const auto r = run_vsl(std::string("render cornell-glossy --res 24x24 --spp 2 ") +
                           (many ? "--lights 1000 --rows 16 --cols 16 " : "") + "--check --quiet --method " + method +
                           " -o " + (dir / "c.exr") + " --stats " + (dir / "c.json"));
    ASSERT_EQ(r.status, 0) << method << ": " << r.output;
    std::ifstream in(dir / "c.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("check")) << method;
    for (const char* stage : stages) {
      ASSERT_TRUE(j["check"].contains(stage)) << method << " " << stage;
      EXPECT_EQ(j["check"][stage].get<int>(), 0) << method << " " << stage;
    }
  }
}

TEST(RobustnessCli, LostDeviceAndTimeoutAreCleanErrors) {
  test::TempDir dir;
  const std::string exr = dir / "keep.exr", png = dir / "keep.png";
  std::ofstream(exr) << "old exr";
  std::ofstream(png) << "old png";
  const std::string args = "render cornell --res 32x32 --quiet -o " + exr + " --png " + png;
  expect_error(run_vsl(args, "VSL_FAULT=device-lost"), "the GPU device was lost");
  expect_error(run_vsl(args, "VSL_FAULT=device-lost VSL_FAULT_AFTER=4"), "VK_ERROR_DEVICE_LOST");
  expect_error(run_vsl(args, "VSL_FAULT=timeout VSL_FAULT_AFTER=2"), "did not finish within");
  expect_error(run_vsl("render cornell --method vsl --lights 500 --res 32x32 --quiet -o " + exr,
                       "VSL_FAULT=device-lost VSL_FAULT_AFTER=3"),
               "the GPU device was lost");
  expect_error(run_vsl(args, "VSL_FAULT=meteor"), "VSL_FAULT: unknown fault 'meteor'");
  EXPECT_EQ(slurp(exr), "old exr");
  EXPECT_EQ(slurp(png), "old png");
  EXPECT_EQ(dir.entries().size(), 2u);  // no temporaries left behind
}

TEST(RobustnessCli, WorkTooBigIsRefusedBeforeItStarts) {
  test::TempDir dir;
  const std::string exr = dir / "keep.exr";
  std::ofstream(exr) << "old exr";
  // Light records over the device's storage-buffer limit (lavapipe: 128 MiB).
  expect_error(run_vsl("render --lights 50000000 --quiet -o " + exr), "storage-buffer limit");
  // A reduced matrix of 4096 rows x 1e6 lights (46 GiB): beyond this machine,
  // unless it has more than 57 GiB (then the case would really run).
  const double gib = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGE_SIZE)) / (1u << 30);
  if (gib < 50.0)
    expect_error(run_vsl("render --lights 1000000 --rows 4096 --quiet -o " + exr), "use fewer rows or lights");
  expect_error(run_vsl("lights --lights 100000000 --quiet"), "use fewer lights");
  EXPECT_EQ(slurp(exr), "old exr");
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(RobustnessCli, BadNumbersInEveryNumericFlag) {
  test::TempDir dir;
  const std::string out = " --quiet -o " + (dir / "x.exr");
  const std::pair<std::string, std::string> cases[] = {
      {"--lights -5", "--lights"},        {"--lights 0", "--lights"},
      {"--lights 1e3", "--lights"},       {"--rows 0", "--rows"},
      {"--cols -1", "--cols"},            {"--radius-k 0", "--radius-k"},
      {"--radius-scale nan", "--radius-scale"}, {"--radius-scale 0", "--radius-scale"},
      {"--radius-scale inf", "--radius-scale"}, {"--vsl-samples nan", "--vsl-samples"},
      {"--vsl-samples 1000", "--vsl-samples"},  {"--clamp nan", "--clamp"},
      {"--clamp -1", "--clamp"},          {"--shadow-res 0", "--shadow-res"},
      {"--shadow-res 99999999", "--shadow-res"}, {"--area-samples -1", "--area-samples"},
      {"--time-limit nan", "--time-limit"}, {"--checkpoint 0", "--checkpoint"},
      {"--res 0x0", "--res"},             {"--res 100000x10", "--res"},
      {"--res nanxnan", "--res"},         {"--fov 0", "--fov"},
      {"--fov 180", "--fov"},             {"--fov nan", "--fov"},
      {"--look-at nan,0,0,0,0,-1", "--look-at"}, {"--look-at 0,0,0,0,0,-1,0,0,0", "up is parallel"},
      {"--method fast", "unknown method 'fast'"}, {"--seed -1", "--seed"},
  };
  for (const auto& [flag, needle] : cases) {
    SCOPED_TRACE(flag);
    expect_error(run_vsl("render cornell " + flag + out), needle);
  }
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace vsl
