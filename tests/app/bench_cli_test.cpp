// `vsl bench`: the quick set writes Google Benchmark JSON whose every figure
// is positive and finite, with the counters each kind of case promises and
// a calibration entry; bad flags get one-line errors and leave no file. No
// timing assertions: figures on this machine are noise-prone by nature.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/process.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

using test::run_vsl;

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

TEST(BenchCli, QuickRunWritesSaneGoogleBenchmarkJson) {
  test::TempDir dir;
  const auto r = run_vsl("bench --quick --json " + (dir / "b.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "b.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("context"));
  EXPECT_GT(std::stod(j["context"]["vsl_calibration_ns_per_sample"].get<std::string>()), 0.0);
  EXPECT_FALSE(j["context"]["vsl_device"].get<std::string>().empty());
  const auto& cases = j["benchmarks"];
  ASSERT_GT(cases.size(), 10u);
  int calibration = 0, columns = 0, shadows = 0, rows = 0, host = 0;
  for (const auto& c : cases) {
    const std::string name = c["name"].get<std::string>();
    SCOPED_TRACE(name);
    EXPECT_FALSE(c.contains("error_occurred")) << c.dump();
    // Every figure positive and finite (fractions may be 0).
    for (const auto& [key, v] : c.items()) {
      if (!v.is_number() || key == "family_index" || key == "per_family_instance_index" || key == "repetition_index" ||
          key == "mis_fraction")
        continue;
      const double x = v.get<double>();
      EXPECT_TRUE(std::isfinite(x) && x > 0.0) << key << " = " << x;
    }
    if (starts_with(name, "calibration/")) {
      ++calibration;
      for (const char* k : {"ns_per_sample", "gflops", "samples"}) EXPECT_TRUE(c.contains(k)) << k;
    } else if (starts_with(name, "columns/")) {
      ++columns;
      for (const char* k : {"pixels", "lights", "samples", "ns_per_sample", "ratio_to_calibration", "lights_per_batch"})
        EXPECT_TRUE(c.contains(k)) << k;
      // Each (pixel, light) pair is at least one sample.
      EXPECT_GE(c["samples"].get<double>(), c["pixels"].get<double>() * c["lights"].get<double>());
    } else if (starts_with(name, "shadow_maps/")) {
      ++shadows;
      for (const char* k : {"shadow_maps", "shadow_maps_per_second", "triangles"}) EXPECT_TRUE(c.contains(k)) << k;
    } else if (starts_with(name, "rows/")) {
      ++rows;
      EXPECT_TRUE(c.contains("ns_per_entry"));
    } else {
      ++host;
    }
  }
  EXPECT_EQ(calibration, 1);
  EXPECT_GE(columns, 9);  // three materials x three methods, at least
  EXPECT_GE(shadows, 1);
  EXPECT_GE(rows, 1);
  EXPECT_GE(host, 3);  // clustering, light tracing, path tracing

  // tools/bench_compare.py on this run: against itself nothing regresses; a
  // case made 1.5x slower is flagged; every GPU case and the calibration
  // 2x slower (a slower device) is no regression once normalised.
  const std::string compare = "python3 '" VSL_SOURCE_DIR "/tools/bench_compare.py' " + (dir / "b.json") + " ";
  auto same = test::run_command(compare + (dir / "b.json") + " 2>&1");
  EXPECT_EQ(same.status, 0) << same.output;
  nlohmann::json slow = j, device = j;
  std::string slowed;
  for (auto& c : slow["benchmarks"])
    if (starts_with(c["name"].get<std::string>(), "columns/glossy/vsl/")) {
      c["real_time"] = c["real_time"].get<double>() * 1.5;
      slowed = c["name"].get<std::string>();
      break;
    }
  for (auto& c : device["benchmarks"])
    if (c["name"].get<std::string>().find("/manual_time") != std::string::npos)
      c["real_time"] = c["real_time"].get<double>() * 2.0;
  std::ofstream(dir / "slow.json") << slow.dump();
  std::ofstream(dir / "device.json") << device.dump();
  auto flagged = test::run_command(compare + (dir / "slow.json") + " 2>&1");
  EXPECT_EQ(flagged.status, 1) << flagged.output;
  EXPECT_NE(flagged.output.find("1 regression(s)"), std::string::npos) << flagged.output;
  EXPECT_NE(flagged.output.find(slowed), std::string::npos) << flagged.output;
  auto normalised = test::run_command(compare + (dir / "device.json") + " 2>&1");
  EXPECT_EQ(normalised.status, 0) << normalised.output;
  EXPECT_NE(normalised.output.find("calibration ratio (contender / baseline): 2.000"), std::string::npos)
      << normalised.output;
  auto garbage = test::run_command(compare + "'" VSL_SOURCE_DIR "/README.md' 2>&1");
  EXPECT_EQ(garbage.status, 2) << garbage.output;
}

TEST(BenchCli, BadFlagsGetOneLineErrorsAndWriteNothing) {
  test::TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"--filter '(' --json " + (dir / "b.json"), "--filter: '(' is not a regular expression"},
      {"--filter no-such-case --json " + (dir / "b.json"), "no case matches --filter 'no-such-case'"},
      {"--repetitions 0", "--repetitions: 0 is out of range"},
      {"--json " + (dir / "missing/b.json"), "cannot write"},
      {"--frames 3", "unknown option '--frames'"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = run_vsl("bench --quick " + args);
    EXPECT_EQ(r.status, 1) << args << ": " << r.output;
    EXPECT_NE(r.output.find(needle), std::string::npos) << "missing '" << needle << "' in: " << r.output;
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(BenchCli, ListPrintsCaseNames) {
  const auto r = run_vsl("bench --quick --list --filter calibration");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("calibration/fma288_gather1"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("columns/"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace vsl
