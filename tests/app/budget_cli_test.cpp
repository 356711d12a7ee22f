// vsl render --budget: the run ends within a band of its budget, prints and
// records its choice, and its error is no worse than the fixed choices it
// weighs given the same time (the same seed, so the noise is shared where
// the choice is the same). The sweep-wide check (2, 8 and 30 s on three
// scenes against every configuration of the tradeoff sweep) is
// tools/budget.sh (docs/budget.md).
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

using test::run_vsl;

double relmse(const std::string& a, const std::string& ref) { return compare_images(read_exr(a), read_exr(ref)).relmse; }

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
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    const double total = j["seconds"]["total"].get<double>();
    // The band: a run stops before a pass that would end past the budget,
    // so it loses at most about a pass; outputs are written after it.
    EXPECT_LE(total, 1.1 * T) << scene;
    EXPECT_GE(total, 0.5 * T) << scene;
    const std::string chosen = j["budget"]["chosen"].get<std::string>();
    EXPECT_EQ(j["settings"]["method"].get<std::string>(), j["budget"]["method"].get<std::string>());
    const double e_budget = relmse(dir / "b.exr", dir / "ref.exr");
    // The fixed choices, given the whole budget each.
    ASSERT_EQ(run_vsl(base + (dir / "pt.exr") + " --method pt --spp 1000000 --time-limit 2").status, 0);
    ASSERT_EQ(run_vsl(base + (dir / "vp.exr") + " --method vsl-progressive --spp 1000000 --time-limit 2").status, 0);
    const double e_pt = relmse(dir / "pt.exr", dir / "ref.exr"), e_vp = relmse(dir / "vp.exr", dir / "ref.exr");
    std::printf("%s, --budget 2: %s, %.2f s, relMSE %.5f; pt %.5f; vsl-progressive (defaults) %.5f\n", scene,
                chosen.c_str(), total, e_budget, e_pt, e_vp);
    // 2x: planning (context, calibrations, pilot; about 0.5 s of the 2 s
    // under the validation layer) leaves the choice about 1.3x fewer passes
    // than a fixed run, and two 32x32 hall renders' relMSE differ by up to
    // 1.3x run to run (the fixed pt: 0.0165-0.0202). A wrong choice costs
    // more: progressive on cornell-glossy is 3.9x pt's error.
    EXPECT_LE(e_budget, 2.0 * std::min(e_pt, e_vp)) << scene << ": " << chosen;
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

}  // namespace
}  // namespace vsl
