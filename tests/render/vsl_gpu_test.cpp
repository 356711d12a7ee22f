// The shared VSL and VPL code run on the GPU (shaders/vsl_eval.comp) equals
// the same code run on the CPU, case by case with the same sample sequence,
// within float tolerance.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "render/vsl_eval.h"
#include "shared/vsl_cases.h"
#include "support/gpu.h"

using namespace vsl;
using namespace vsl::test;

TEST(VslGpu, MatchesCpuCaseByCase) {
  std::vector<shader::EvalCase> cases;
  Pcg32 rng(2024);
  const Material* mats[] = {&kDiffuse, &kPlastic, &kGlossy, &kAniso};
  for (int i = 0; i < 2000; ++i) {
    const Material& mx = *mats[rng.next() % 4];
    const Material& mp = *mats[rng.next() % 4];
    shader::EvalCase c{};
    c.receiver = receiver_record(mx, unit(rng.uniform() - 0.5f, rng.uniform() - 0.5f, 0.05f + rng.uniform()));
    const float d = 0.05f + 2.0f * rng.uniform();
    const float q = std::exp(std::log(0.3f) + rng.uniform() * std::log(3000.0f));  // d/r from 0.3 to 1000
    c.light = surface_light(mp, unit(rng.uniform() - 0.5f, rng.uniform() - 0.5f, 0.1f + rng.uniform()), d, d / q,
                            unit(rng.uniform() - 0.5f, rng.uniform() - 0.5f, -1.0f));
    c.params = glm::uvec4(i % 3 == 0 ? 0u : 1u + rng.next() % 16, rng.next(), uint32_t(i % 7 == 0 ? EVAL_VPL : EVAL_VSL), 0u);
    if (i % 11 == 0) {
      c.params.z = EVAL_VPL_DIFFUSE;
      c.clamp_max.x = 0.5f;
    }
    cases.push_back(c);
  }
  auto ctx = test::make_test_context();
  const std::vector<glm::vec3> gpu = evaluate_on_gpu(*ctx, cases);
  ASSERT_EQ(gpu.size(), cases.size());
  int close = 0, nonzero = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const glm::vec3 cpu = shader::evaluate_case(cases[i]);
    const float scale = std::max({cpu.x, cpu.y, cpu.z, 1e-20f});
    const float err = std::max({std::abs(gpu[i].x - cpu.x), std::abs(gpu[i].y - cpu.y), std::abs(gpu[i].z - cpu.z)}) / scale;
    ASSERT_TRUE(std::isfinite(gpu[i].x) && std::isfinite(gpu[i].y) && std::isfinite(gpu[i].z)) << i;
    if (cpu.x > 0.0f) ++nonzero;
    if (err < 1e-3f) ++close;
    worst = std::max(worst, double(err));
  }
  // Transcendentals differ in their last bits between the two sides, so a
  // sample on the very edge of the cone may be kept by one and rejected by
  // the other: allow a handful of such cases, and nothing else.
  EXPECT_GE(close, int(cases.size()) - 10) << "worst relative error " << worst;
  EXPECT_GT(nonzero, 1000);
  EXPECT_EQ(ctx->validation_messages(), 0);
}
