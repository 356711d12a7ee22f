// The `vsl` command as a user meets it: help, bad flags with one-line errors
// and a nonzero exit, no output file left behind by a failed run, and never
// an existing output clobbered.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "support/process.h"

namespace fs = std::filesystem;
using vsl::test::expect_one_line_error;
using vsl::test::run_vsl;

namespace {

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsl-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  bool empty_dir() const { return fs::is_empty(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(Cli, HelpForEveryCommand) {
  auto r = run_vsl("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("render"), std::string::npos);
  r = run_vsl("render --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--res WxH"), std::string::npos);
  r = run_vsl("help render");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--spp"), std::string::npos);
  r = run_vsl("devices");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("0: "), std::string::npos);
}

// The README's `vsl render` usage block is the help's option list, line for
// line, so the documentation cannot drift from the program.
TEST_F(Cli, ReadmeUsageIsTheHelp) {
  std::ifstream in(VSL_SOURCE_DIR "/README.md");
  std::string line, readme;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "vsl render [SCENE] [options]") inside = true;
    else if (inside && line == "```") break;
    else if (inside) readme += line + "\n";
  }
  ASSERT_FALSE(readme.empty()) << "no 'vsl render [SCENE] [options]' block in README.md";
  const auto r = run_vsl("help render");
  ASSERT_EQ(r.status, 0);
  const std::size_t from = r.output.find("  -o FILE"), to = r.output.find("  -h, --help");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(readme, r.output.substr(from, to - from));
}

TEST_F(Cli, BadFlagsAreRefused) {
  const std::string out = " -o " + path("x.exr") + " --quiet";
  expect_one_line_error(run_vsl(""), "no command");
  expect_one_line_error(run_vsl("paint"), "unknown command 'paint'");
  expect_one_line_error(run_vsl("render --res 0x0" + out), "--res");
  expect_one_line_error(run_vsl("render --res 64" + out), "--res");
  // More triangles than this machine's memory holds: refused before any is made.
  expect_one_line_error(run_vsl("render cornell --subdivide 268435456" + out), "--subdivide 268435456: about");
  expect_one_line_error(run_vsl("render --res 64x-3" + out), "--res");
  expect_one_line_error(run_vsl("render --spp -1" + out), "--spp");
  expect_one_line_error(run_vsl("render --spp many" + out), "--spp");
  expect_one_line_error(run_vsl("render --method vsl-progressive --radius-alpha 0" + out), "--radius-alpha");
  expect_one_line_error(run_vsl("render --method vsl-progressive --radius-alpha 1.5" + out), "--radius-alpha");
  expect_one_line_error(run_vsl("render --method progressive" + out), "unknown method 'progressive'");
  expect_one_line_error(run_vsl("render --exposure nan" + out), "--exposure");
  expect_one_line_error(run_vsl("render --exposure inf" + out), "--exposure");
  expect_one_line_error(run_vsl("render" + out + " --res"), "--res: missing value");
  expect_one_line_error(run_vsl("render --seed" + out), "--seed: expected an integer");
  expect_one_line_error(run_vsl("render --frobnicate" + out), "unknown option '--frobnicate'");
  expect_one_line_error(run_vsl("render no-such-scene" + out), "unknown scene 'no-such-scene'");
  expect_one_line_error(run_vsl("render --device 99" + out), "--device 99");
  expect_one_line_error(run_vsl("render --device NoSuchGpu" + out), "--device NoSuchGpu");
  EXPECT_TRUE(empty_dir());
}

TEST_F(Cli, UnwritableOutputFailsBeforeRendering) {
  expect_one_line_error(run_vsl("render cornell --quiet -o /nonexistent-dir/x.exr"), "/nonexistent-dir/x.exr");
  expect_one_line_error(run_vsl("render cornell --quiet -o " + path("x.exr") + " --png /nonexistent-dir/x.png"),
                        "/nonexistent-dir/x.png");
  expect_one_line_error(run_vsl("render cornell --quiet -o " + dir_.string()), "is a directory");
  EXPECT_TRUE(empty_dir());
}

TEST_F(Cli, FailedRunNeverClobbersExistingOutput) {
  const std::string exr = path("keep.exr"), png = path("keep.png");
  std::ofstream(exr) << "old exr";
  std::ofstream(png) << "old png";
  const std::string bad = path("bad.gltf");
  std::ofstream(bad) << "{ \"asset\": {\"version\": \"2.0\"}, \"nodes\": [";  // truncated JSON
  expect_one_line_error(run_vsl("render " + bad + " --quiet -o " + exr + " --png " + png), "bad.gltf");
  std::ifstream a(exr), b(png);
  std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_EQ(sa, "old exr");
  EXPECT_EQ(sb, "old png");
  // Nothing else appeared: no temporaries, no partial files.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 3);
}

TEST_F(Cli, RenderWritesExrPngAndStats) {
  const std::string exr = path("c.exr"), png = path("c.png"), stats = path("c.json");
  const auto r = run_vsl("render cornell --res 48x32 --shadow-res 128 -o " + exr +
                         " --png " + png + " --stats " + stats + " --validate");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + exr), std::string::npos) << r.output;
  vsl::Metadata meta;
  const vsl::Image img = vsl::read_exr(exr, &meta);
  EXPECT_EQ(img.width, 48);
  EXPECT_EQ(img.height, 32);
  EXPECT_EQ(img.count_nonfinite(), 0u);
  bool has_rev = false, has_scene = false;
  for (const auto& [k, v] : meta) {
    has_rev |= k == "vsl:gitRevision" && !v.empty();
    has_scene |= k == "vsl:scene" && v == "cornell";
  }
  EXPECT_TRUE(has_rev);
  EXPECT_TRUE(has_scene);
  EXPECT_TRUE(fs::file_size(png) > 8);
  std::ifstream js(stats);
  std::string text((std::istreambuf_iterator<char>(js)), {});
  for (const char* key : {"\"gpu_seconds\"", "\"shadow_maps\"", "\"triangles\"", "\"device\"",
                          "\"width\": 48", "\"validation_messages\": 0"})
    EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
}

// --stats's MRCS diagnostics: one cluster holds every light; no
// representative weighs more than its cluster's size over the defensive mix
// (p >= mix / size for every light, 0.05 by default). Brute force (--cols 0,
// or as many columns as lights) samples no rows and reports no "mrcs".
TEST_F(Cli, StatsReportMrcsWeights) {
  auto stats_of = [&](const std::string& flags) {
    const std::string json = path("m.json");
    const auto r = run_vsl("render cornell --quiet --res 32x24 --shadow-res 64 --lights 150 " + flags + " -o " +
                           path("m.exr") + " --stats " + json);
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream in(json);
    return nlohmann::json::parse(in);
  };
  const nlohmann::json one = stats_of("--rows 24 --cols 1");
  const auto n = one["counts"]["virtual_lights"].get<std::size_t>();
  ASSERT_GT(n, 100u);
  EXPECT_EQ(one["counts"]["columns"].get<std::size_t>(), 1u);
  const auto& m1 = one["mrcs"];
  EXPECT_EQ(m1["largest_weight_cluster"].get<std::size_t>(), n);
  EXPECT_GE(m1["largest_weight"].get<double>(), 1.0);
  EXPECT_NEAR(m1["max_weight_over_size"].get<double>(), m1["largest_weight"].get<double>() / double(n), 1e-6);
  // The open box's walls see the light: most lights reach some row.
  EXPECT_LT(m1["empty_columns"].get<std::size_t>(), n / 2);

  for (const char* flags : {"--rows 24 --cols 8", "--rows 24 --cols 40"}) {
    const nlohmann::json j = stats_of(flags);
    const auto& m = j["mrcs"];
    EXPECT_GE(m["largest_weight_cluster"].get<std::size_t>(), 1u) << flags;
    EXPECT_LE(m["largest_weight_cluster"].get<std::size_t>(), n) << flags;
    EXPECT_LE(m["largest_weight"].get<double>(), double(n) / 0.05 * (1.0 + 1e-6)) << flags;
    EXPECT_GT(m["max_weight_over_size"].get<double>(), 0.0) << flags;
    EXPECT_LE(m["max_weight_over_size"].get<double>(), 1.0 / 0.05 * (1.0 + 1e-6)) << flags;
  }
  EXPECT_FALSE(stats_of("--cols 0").contains("mrcs"));
  EXPECT_FALSE(stats_of("--cols 100000").contains("mrcs"));
}

// Synchronization validation on a whole render, not only the core checks.
TEST_F(Cli, SyncValidationClean) {
  const auto r = run_vsl("render cornell-glossy --quiet --res 32x32 --spp 2 --shadow-res 64 -o " +
                             path("s.exr"),
                         "VSL_VALIDATION=sync");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
}

// Every file of the loader's malformed corpus, through the command: one-line
// error naming the file, exit 1, and no output file.
TEST_F(Cli, MalformedCorpusLeavesNoOutput) {
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(VSL_TEST_DATA "/malformed")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    const auto r = run_vsl("render '" + entry.path().string() + "' --quiet -o " + path("out.exr"));
    expect_one_line_error(r, entry.path().filename().string());
    EXPECT_TRUE(empty_dir()) << entry.path();
    ++cases;
  }
  EXPECT_GE(cases, 60);
}

// vsl lights: the summary keys, and the power bookkeeping they expose. The
// shipped box has one emitter colour, so every path leaves with the same Phi
// and the bounce-0 records sum to the emitted power exactly.
TEST_F(Cli, LightsWritesTheSummary) {
  const std::string json = path("l.json");
  const auto r = run_vsl("lights cornell-glossy --lights 10000 --seed 3 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("virtual lights"), std::string::npos);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"count", "emitted_power", "by_bounce", "radius", "seconds"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GE(j["count"].get<long>(), 10000);
  std::size_t total = 0;
  for (const auto& b : j["by_bounce"]) total += b["count"].get<std::size_t>();
  EXPECT_EQ(total, j["count"].get<std::size_t>());
  const auto& b0 = j["by_bounce"][0];
  EXPECT_EQ(b0["bounce"].get<int>(), 0);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(b0["power"][c].get<double>(), j["emitted_power"][c].get<double>(), 1e-6 * j["emitted_power"][c].get<double>());
  // The box is open at the front: the first hits get less than was emitted.
  EXPECT_LT(j["by_bounce"][1]["power"][0].get<double>(), j["emitted_power"][0].get<double>());
  const auto& rad = j["radius"];
  EXPECT_LE(rad["min"].get<double>(), rad["median"].get<double>());
  EXPECT_LE(rad["median"].get<double>(), rad["max"].get<double>());
  EXPECT_GT(rad["min"].get<double>(), 0.0);
}

TEST_F(Cli, LightsBadFlags) {
  expect_one_line_error(run_vsl("lights --lights 0"), "--lights");
  expect_one_line_error(run_vsl("lights --radius-k -2"), "--radius-k");
  expect_one_line_error(run_vsl("lights --radius-scale nan"), "--radius-scale");
  expect_one_line_error(run_vsl("lights --json /nonexistent-dir/l.json"), "/nonexistent-dir/l.json");
  expect_one_line_error(run_vsl("lights no-such-scene"), "unknown scene");
  EXPECT_TRUE(empty_dir());
}

// Every method renders validation-clean from the command line, and writes
// its parameters and stage times under stable keys.
TEST_F(Cli, EveryMethodRendersCleanly) {
  for (const char* method : {"vsl", "vpl", "vpl-clamped", "direct"}) {
    const std::string stats = path(std::string(method) + ".json");
    // Each method takes only its own flags (the others are refused).
    const std::string own = std::string(method) == "direct" ? " --area-samples 8" : " --lights 800 --rows 16 --cols 24";
    const auto r = run_vsl(std::string("render cornell-glossy --quiet --validate --res 32x24 --shadow-res 64") + own +
                               " --method " + method + " -o " + path(std::string(method) + ".exr") + " --stats " + stats,
                           "VSL_VALIDATION=sync");
    ASSERT_EQ(r.status, 0) << method << ": " << r.output;
    EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["settings"]["method"].get<std::string>(), method);
    EXPECT_EQ(j["validation_messages"].get<int>(), 0);
    EXPECT_EQ(j["nonfinite_values"].get<int>(), 0);
    if (std::string(method) != "direct") {
      EXPECT_GE(j["counts"]["virtual_lights"].get<int>(), 800);
      EXPECT_EQ(j["counts"]["columns"].get<int>(), 24);
      EXPECT_EQ(j["counts"]["rows"].get<int>(), 16);
      for (const char* stage : {"shadow_maps", "columns", "gbuffer"})
        EXPECT_TRUE(j["gpu_seconds"].contains(stage)) << method << " " << stage;
      // The light culling's pairs: kept of all, and of those the cone-only loop's (the VSL's only).
      const auto all = j["counts"]["tile_light_pairs"].get<std::uint64_t>();
      const auto kept = j["counts"]["tile_light_pairs_kept"].get<std::uint64_t>();
      const auto cone = j["counts"]["tile_light_pairs_cone_only"].get<std::uint64_t>();
      EXPECT_GT(all, 0u) << method;
      EXPECT_LE(kept, all) << method;
      EXPECT_LE(cone, kept) << method;
      if (std::string(method) != "vsl") {
        EXPECT_EQ(cone, 0u) << method;
      }
      // The rows run on the host by default (--rows-on host).
      for (const char* stage : {"bvh", "lights", "rows", "clustering"})
        EXPECT_TRUE(j["host_seconds"].contains(stage)) << stage;
    }
  }
  expect_one_line_error(run_vsl("render --method photon -o " + path("x.exr")), "unknown method 'photon'");
  expect_one_line_error(run_vsl("render --vsl-samples 0 -o " + path("x.exr")), "--vsl-samples");
  expect_one_line_error(run_vsl("render --clamp -1 -o " + path("x.exr")), "--clamp");
}

// The reference path tracer from the command line: passes, time limit,
// checkpoints, and Ctrl-C writing what is done instead of losing it.
TEST_F(Cli, PathTracerPassesTimeLimitCheckpointsAndInterrupt) {
  const std::string exr = path("pt.exr"), stats = path("pt.json");
  auto r = run_vsl("render cornell --method pt --spp 6 --res 24x16 --quiet -o " + exr + " --stats " + stats);
  ASSERT_EQ(r.status, 0) << r.output;
  {
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["path_tracer"]["passes"].get<int>(), 6);
    EXPECT_EQ(j["path_tracer"]["paths"].get<long>(), 6 * 24 * 16);
    EXPECT_GT(j["path_tracer"]["paths_per_second"].get<double>(), 0.0);
    // Every camera path casts its primary ray; the closed box also needs
    // shadow rays and bounces, so the count must exceed one per path.
    EXPECT_GT(j["path_tracer"]["rays"].get<long>(), 6 * 24 * 16);
    EXPECT_GE(j["path_tracer"]["threads"].get<int>(), 1);
    EXPECT_EQ(vsl::read_exr(exr).count_nonfinite(), 0u);
  }
  r = run_vsl("render cornell --method pt --spp 1000000 --time-limit 0.5 --res 24x16 --quiet -o " + exr +
              " --stats " + stats);
  ASSERT_EQ(r.status, 0) << r.output;
  {
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_LT(j["path_tracer"]["passes"].get<long>(), 1000000);
    EXPECT_LT(j["seconds"]["render"].get<double>(), 30.0);
  }
  // Interrupted: the outputs appear, complete, with the passes done.
  const std::string ie = path("int.exr"), is = path("int.json");
  const std::string cmd = "sh -c \"'" VSL_BINARY "' render cornell --method pt --spp 1000000 --res 32x32 --quiet "
                          "--checkpoint 50 -o " + ie + " --stats " + is + " & pid=\\$!; sleep 1; kill -INT \\$pid; wait \\$pid\"";
  const int st = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(st), 0);
  std::ifstream in(is);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["path_tracer"]["interrupted"].get<bool>());
  EXPECT_GT(j["path_tracer"]["passes"].get<int>(), 0);
  EXPECT_EQ(vsl::read_exr(ie).width, 32);
  expect_one_line_error(run_vsl("render --method pt --time-limit 0 -o " + path("x.exr")), "--time-limit");
  expect_one_line_error(run_vsl("render --method pt --checkpoint 0 -o " + path("x.exr")), "--checkpoint");
}


// Progressive VSL from the command line: --spp passes, --time-limit,
// --checkpoint and Ctrl-C as for the path tracer, recorded in --stats.
TEST_F(Cli, ProgressiveVslPassesTimeLimitCheckpointsAndInterrupt) {
  const std::string exr = path("p.exr"), stats = path("p.json");
  const std::string small = " --res 16x16 --lights 200 --rows 16 --cols 16 --quiet";
  auto r = run_vsl("render cornell-glossy --method vsl-progressive --spp 5 --checkpoint 2 --radius-alpha 0.5" + small + " -o " + exr +
                   " --stats " + stats);
  ASSERT_EQ(r.status, 0) << r.output;
  {
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["settings"]["method"].get<std::string>(), "vsl-progressive");
    EXPECT_EQ(j["progressive"]["passes"].get<int>(), 5);
    EXPECT_NEAR(j["progressive"]["last_radius_factor"].get<double>(),
                std::sqrt(1.5 / 2 * 2.5 / 3 * 3.5 / 4 * 4.5 / 5), 1e-6);
    // Summed over the passes (the light tracer stops at a whole path).
    EXPECT_GE(j["counts"]["virtual_lights"].get<long>(), 5 * 200);
    EXPECT_LE(j["counts"]["virtual_lights"].get<long>(), 5 * 220);
    EXPECT_EQ(vsl::read_exr(exr).count_nonfinite(), 0u);
  }
  r = run_vsl("render cornell-glossy --method vsl-progressive --spp 100000 --time-limit 1" + small + " -o " + exr +
              " --stats " + stats);
  ASSERT_EQ(r.status, 0) << r.output;
  {
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_GE(j["progressive"]["passes"].get<int>(), 1);
    EXPECT_LT(j["progressive"]["passes"].get<int>(), 100000);
  }
  const std::string ie = path("int.exr"), is = path("int.json");
  const std::string cmd = "sh -c \"'" VSL_BINARY "' render cornell-glossy --method vsl-progressive --spp 100000" +
                          small + " -o " + ie + " --stats " + is +
                          " & pid=\\$!; sleep 3; kill -INT \\$pid; wait \\$pid\"";
  const int st = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(st), 0);
  std::ifstream in(is);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["progressive"]["interrupted"].get<bool>());
  EXPECT_GT(j["progressive"]["passes"].get<int>(), 0);
  EXPECT_EQ(vsl::read_exr(ie).width, 16);
}

// A flag works where its command's help lists it, and is refused elsewhere
// (it would otherwise be accepted and silently ignored).
TEST_F(Cli, FlagsOutsideTheirCommandAreRefused) {
  const std::pair<const char*, const char*> refused[] = {
      {"lights cornell --spp 4", "--spp does not apply to 'vsl lights'"},
      {"lights cornell --budget 5", "--budget does not apply to 'vsl lights'"},
      // Render flags that the chosen method does not read.
      {"render cornell --method pt --lights 100", "--lights applies to the many-light methods"},
      {"render cornell --method direct --cols 5", "not --method direct"},
      {"render cornell --method vsl --clamp 0.1", "--clamp applies to vpl-clamped, not --method vsl"},
      {"render cornell --method vpl --radius-scale 2", "--radius-scale applies to vsl and vsl-progressive"},
      {"render cornell --method vsl --radius-alpha 0.5", "--radius-alpha applies to vsl-progressive"},
      {"render cornell --method vsl --time-limit 3", "--time-limit applies to pt and vsl-progressive"},
      {"render cornell --method pt --shadow-res 64", "not --method pt"},
      {"render cornell --method pt --validate", "--validate applies to the GPU methods"},
      {"render cornell --method vsl --area-samples 4", "--area-samples applies to direct"},
      {"render cornell --method direct --indirect-only", "--indirect-only applies to every method but direct"},
      {"render cornell --budget 5 --clamp 0.1", "which --budget never runs"},
      {"render cornell --cols 0 --rows 500", "--rows applies to MRCS (--cols N > 0)"},
      {"render cornell --cols 0 --rows-on gpu", "--rows-on applies to MRCS (--cols N > 0)"},
      {"lights cornell --pixel-centres", "--pixel-centres does not apply to 'vsl lights'"},
      {"render cornell --radius-constant 0.1", "--radius-constant does not apply to 'vsl render'"},
      {"bench --lights 5", "--lights does not apply to 'vsl bench'"},
      {"compare a.exr b.exr --seed 3", "--seed does not apply to 'vsl compare'"},
      {"devices --res 8x8", "--res does not apply to 'vsl devices'"},
  };
  for (const auto& [args, needle] : refused) expect_one_line_error(run_vsl(args), needle);
}

