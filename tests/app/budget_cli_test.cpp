// vsl render --budget: the run ends within a band of its budget, prints and
// records its choice, and its error is no worse than the fixed choices it
// weighs given the time the choice had (the same seed, so the noise is
// shared where the choice is the same); at 8 and 30 s, the band alone. The
// sweep-wide check (2, 8 and 30 s on six scenes against every configuration
// of the tradeoff sweep) is tools/budget.sh (docs/budget.md).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/image.h"
#include "core/metrics.h"
#include "render/budget_model.h"
#include "support/process.h"
#include "../core/temp_dir.h"

namespace vsl {
namespace {

using test::run_vsl;

double relmse(const std::string& a, const std::string& ref) { return compare_images(read_exr(a), read_exr(ref)).relmse; }

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(BudgetCli, EndsWithinItsBudgetNoWorseThanTheFixedChoices) {
  test::TempDir dir;
  const double T = 2.0;
  for (const char* scene : {"cornell-glossy", "hall"}) {
    const std::string base = std::string("render ") + scene + " --res 32x32 --pixel-centres --quiet -o ";
    // Its own seed: the runs below use seed 1, whose passes must not be the reference's.
    ASSERT_EQ(run_vsl(base + (dir / "ref.exr") + " --method pt --spp 4096 --seed 99").status, 0);
    const std::string stats = dir / "b.json";
    const auto r = run_vsl(base + (dir / "b.exr") + " --budget 2 --stats " + stats);
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json j = read_json(stats);
    const double total = j["seconds"]["total"].get<double>();
    // The band: a run stops before a pass that would end past the budget,
    // so it loses at most about a pass; outputs are written after it.
    EXPECT_LE(total, 1.1 * T) << scene;
    EXPECT_GE(total, 0.5 * T) << scene;
    const std::string chosen = j["budget"]["chosen"].get<std::string>();
    EXPECT_EQ(j["settings"]["method"].get<std::string>(), j["budget"]["method"].get<std::string>());
    const double e_budget = relmse(dir / "b.exr", dir / "ref.exr");

    // The fixed choices, each given the time the choice had: the budget less
    // its planning, which a cold shader cache can make most of it. A fixed
    // run that overruns it by more than a tenth is cut to one pass fewer
    // (--spp counts a progressive run's passes, the same passes); one whose
    // first pass overruns does not fit. The candidates the model says need
    // over twice that time per pass are not run (the 40k-light one: 6 s).
    const double t = T - j["budget"]["planning_seconds"].get<double>();
    ASSERT_GT(t, 0.0);
    const std::string tl = " --time-limit " + std::to_string(t) + " --stats " + (dir / "f.json");
    std::string best = "none";
    double e_best = std::numeric_limits<double>::infinity();
    auto fixed = [&](const std::string& name, const std::string& flags) {
      const std::string out = dir / "f.exr";
      ASSERT_EQ(run_vsl(base + out + flags + " --spp 1000000" + tl).status, 0) << name;
      nlohmann::json f = read_json(dir / "f.json");
      const int passes = f[f.contains("progressive") ? "progressive" : "path_tracer"]["passes"].get<int>();
      if (f["seconds"]["render"].get<double>() > 1.1 * t) {
        if (passes == 1) return;
        ASSERT_EQ(run_vsl(base + out + flags + " --spp " + std::to_string(passes - 1) + tl).status, 0) << name;
      }
      const double e = relmse(out, dir / "ref.exr");
      std::printf("  fixed %s: relMSE %.5f\n", name.c_str(), e);
      if (e < e_best) e_best = e, best = name;
    };
    fixed("pt", " --method pt");
    const auto& cands = j["budget"]["candidates"];
    for (std::size_t i = 0; i < std::size(budget_model::kVslPasses); ++i) {
      const budget_model::VslPass& v = budget_model::kVslPasses[i];
      ASSERT_LT(i + 1, cands.size());
      if (cands[i + 1]["pass_seconds"].get<double>() > 2.0 * t) continue;
      fixed(cands[i + 1]["name"].get<std::string>(), " --method vsl-progressive --lights " + std::to_string(v.lights) +
                                                         " --rows " + std::to_string(v.rows) + " --cols " +
                                                         std::to_string(v.cols));
    }
    std::printf("%s, --budget 2: %s, %.2f s (%.2f s after planning), relMSE %.5f; the best fixed: %s, %.5f\n", scene,
                chosen.c_str(), total, t, e_budget, best.c_str(), e_best);
    ASSERT_TRUE(std::isfinite(e_best)) << scene;
    // 2x: two 32x32 hall renders' relMSE differ by up to 1.3x run to run
    // (the fixed pt: 0.0165-0.0202), and the budget's own run stops before a
    // pass that would overrun where a fixed one may end just past. A wrong
    // choice costs more: progressive on cornell-glossy is 3.9x pt's error.
    EXPECT_LE(e_budget, 2.0 * e_best) << scene << ": " << chosen << " against " << best;
  }
}

// The longer budgets (2 s is above): whichever method each run
// chooses, it ends between 0.5 and 1.1 times its budget and writes a finite
// image. At 64x64 the choices differ (here: one pass of 10k-light VSL at
// 8 s, the path tracer at 30 s); at 32x32 every one was the path tracer.
// Against the sweep's configurations: tools/budget.sh.
TEST(BudgetCli, LongerBudgetsEndWithinTheirBand) {
  test::TempDir dir;
  for (const char* scene : {"hall", "tableau"})
    for (int T : {8, 30}) {
      const std::string stats = dir / "b.json";
      const auto r = run_vsl(std::string("render ") + scene + " --res 64x64 --quiet -o " + (dir / "b.exr") +
                             " --budget " + std::to_string(T) + " --stats " + stats);
      ASSERT_EQ(r.status, 0) << r.output;
      const nlohmann::json j = read_json(stats);
      const double total = j["seconds"]["total"].get<double>();
      std::printf("%s, --budget %d: %s, %.2f s\n", scene, T, j["budget"]["chosen"].get<std::string>().c_str(), total);
      EXPECT_LE(total, 1.1 * T) << scene;
      EXPECT_GE(total, 0.5 * T) << scene;
      EXPECT_EQ(read_exr(dir / "b.exr").count_nonfinite(), 0u) << scene;
    }
}

TEST(BudgetCli, RefusesTheSettingsItChooses) {
  for (const char* f : {"--method pt", "--spp 4", "--time-limit 3", "--lights 100", "--rows 10", "--cols 10"}) {
    const auto r = run_vsl(std::string("render cornell --budget 2 --quiet ") + f);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find("--budget chooses the method and its settings"), std::string::npos) << r.output;
  }
  EXPECT_EQ(run_vsl("render cornell --budget 0 --quiet").status, 1);
}

// A budget that start-up or planning alone spends: one line naming --budget, exit 1,
// and no output written.
TEST(BudgetCli, TooShortABudgetSaysSoAndWritesNothing) {
  test::TempDir dir;
  const auto r = run_vsl("render cornell --budget 0.1 --quiet -o " + (dir / "b.exr"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("--budget"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give more time"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.exr"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b.png"));
}

}  // namespace
}  // namespace vsl
