// The estimators agree (issue 12). The path tracer and brute-force
// unclamped VPLs are both unbiased estimators of one image, so on every
// shipped scene and on scenes built to attack the renderer (a thin shelf, a
// zero-thickness room lit by a sun through its window, surfaces seen and lit
// from behind, a point light next to a ceiling) their means over the image
// and its quadrants must agree within a bound derived from both estimators'
// measured noise: 4 standard errors of the difference, over independent runs.
// The VPLs here are gathered on the CPU with ray-traced visibility (16 runs:
// their splotches are heavy-tailed, and 4 runs miss the rare bright ones);
// two more checks tie the GPU renderer to them:
//   - GPU VSLs (brute force, 4 runs) stay within each scene's stated bias
//     bound of the VPLs: the spheres' blur (README, "What the estimators
//     leave out");
//   - on one light set with the same sample streams, the GPU's VSL image
//     equals the CPU's but for shadow-map visibility: within its stated bound.
// This catches a light that leaks, energy a shadow ray loses, and a feature
// only one estimator has.
#include <cstdio>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "scene/builtin.h"
#include "support/adversarial_scenes.h"
#include "support/cpu_many_light.h"
#include "support/agreement.h"
#include "support/estimators.h"
#include "render/many_light.h"
#include "support/gpu.h"

using namespace vsl;
using test::Estimate;
using test::Region;

namespace {

struct Case {
  std::string name;
  std::function<Scene()> scene;
  int size = 24;
  int pt_spp = 64;                  // per path-tracer run
  std::uint64_t lights = 1500;      // per run
  double vsl_bias = 0.15;           // stated bound on |VSL - VPL| / VPL
  double visibility_bias = 0.03;    // stated bound on |GPU - CPU| / CPU, one light set
};

const int kPtRuns = 4;
const int kVplRuns = 16;
const int kVslRuns = 4;
const double kZ = 4.0;

std::vector<Region> regions() {
  return {test::whole_image(),
          {"top left", 0.0f, 0.5f, 0.0f, 0.5f},
          {"top right", 0.5f, 1.0f, 0.0f, 0.5f},
          {"bottom left", 0.0f, 0.5f, 0.5f, 1.0f},
          {"bottom right", 0.5f, 1.0f, 0.5f, 1.0f}};
}

Scene shipped(const char* name) { return load_scene(name); }

std::vector<Case> cases() {
  //        name                 scene                                           size spp lights vsl  visibility
  return {
      {"cornell", [] { return shipped("cornell"); }, 24, 64, 1500, 0.12},
      {"cornell_glossy", [] { return shipped("cornell-glossy"); }, 24, 64, 1500, 0.12},
      {"tableau", [] { return shipped("tableau"); }, 24, 64, 1500, 0.25},
      {"hall", [] { return shipped("hall"); }, 24, 64, 1500, 0.15},
      {"furnace", [] { return shipped("furnace"); }, 12, 32, 1500, 0.05},
      {"kitchen", [] { return shipped("kitchen"); }, 24, 128, 2500, 0.25},
      {"thin_shelf", [] { return test::thin_shelf_scene(false); }, 24, 64, 1500, 0.05},
      {"under_thin_shelf", [] { return test::thin_shelf_scene(true); }, 16, 128, 1500, 0.1},
      {"sun_room", [] { return test::sun_room_scene(); }, 24, 128, 2500, 0.25, 0.15},
      {"backface", [] { return test::backface_scene(); }, 16, 16, 500, 0.02},
      {"point_near_ceiling", [] { return test::point_near_ceiling_scene(); }, 24, 64, 1500, 0.12},
  };
}

class Agreement : public ::testing::TestWithParam<Case> {};

}  // namespace

void report(const Case& c, const Region& r, const char* what, const Estimate& a, const Estimate& b) {
  std::printf("Agreement %s, %s: %s %s vs %s (ratio %.3f)\n", c.name.c_str(), r.name.c_str(), what,
              test::describe(a).c_str(), test::describe(b).c_str(), b.mean / std::max(a.mean, 1e-30));
}

TEST_P(Agreement, PathTracerVplAndVsl) {
  const Case& c = GetParam();
  const Scene scene = c.scene();
  const RayScene rays(scene);
  RenderSettings s;
  s.width = s.height = c.size;
  s.quiet = true;
  s.lights = c.lights;
  s.cols = 0;  // brute force: every light a column
  s.light_shadow_resolution = std::getenv("VSL_AGREE_RES") ? std::atoi(std::getenv("VSL_AGREE_RES")) : 128;
  const std::vector<Region> rs = regions();

  const std::vector<Estimate> pt = test::region_estimates(test::pt_runs(scene, s, kPtRuns, c.pt_spp), rs);
  std::vector<Image> vpl_runs;
  for (int k = 1; k <= kVplRuns; ++k) {
    s.seed = std::uint64_t(k);
    vpl_runs.push_back(test::cpu_many_light(scene, rays, make_virtual_lights(scene, s), GatherMethod::Vpl, c.size,
                                            c.size, std::uint32_t(k)));
  }
  const std::vector<Estimate> vpl = test::region_estimates(vpl_runs, rs);

  auto ctx = test::make_test_context();
  s.method = Method::Vsl;
  std::vector<Image> vsl_runs;
  Image cpu_vsl;
  for (int k = 1; k <= kVslRuns; ++k) {
    s.seed = s.cluster_seed = std::uint64_t(k);
    const std::vector<shader::VslLight> lights = make_virtual_lights(scene, s);
    vsl_runs.push_back(render_lights(*ctx, scene, s, lights).image);
    if (k == 1) cpu_vsl = test::cpu_many_light(scene, rays, lights, GatherMethod::Vsl, c.size, c.size, 1u);
  }
  const std::vector<Estimate> vsl = test::region_estimates(vsl_runs, rs);

  // Regions darker than this share of the image are compared absolutely.
  const double floor = 1e-3 * std::max(pt[0].mean, 1e-12);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    report(c, rs[i], "pt/vpl", pt[i], vpl[i]);
    EXPECT_TRUE(test::agree(pt[i], vpl[i], kZ, 0.0, floor))
        << c.name << ", " << rs[i].name << ": path tracer " << test::describe(pt[i]) << " vs VPL "
        << test::describe(vpl[i]) << ", allowed " << test::allowed_difference(pt[i], vpl[i], kZ, 0.0, floor);
    report(c, rs[i], "vpl/vsl", vpl[i], vsl[i]);
    EXPECT_TRUE(test::agree(vpl[i], vsl[i], kZ, c.vsl_bias, floor))
        << c.name << ", " << rs[i].name << ": VPL " << test::describe(vpl[i]) << " vs VSL " << test::describe(vsl[i])
        << ", allowed " << test::allowed_difference(vpl[i], vsl[i], kZ, c.vsl_bias, floor);
    const Estimate cpu{test::region_mean(cpu_vsl, rs[i]), 0.0, 1};
    const Estimate gpu{test::region_mean(vsl_runs[0], rs[i]), 0.0, 1};
    report(c, rs[i], "cpu/gpu vsl", cpu, gpu);
    EXPECT_TRUE(test::agree(cpu, gpu, 0.0, c.visibility_bias, floor))
        << c.name << ", " << rs[i].name << ": GPU VSL " << gpu.mean << " vs the CPU's " << cpu.mean
        << " on the same light set (shadow maps against rays)";
  }
  EXPECT_GT(pt[0].mean, 0.0) << "the scene is lit";
  EXPECT_EQ(ctx->validation_messages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Agreement, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.name; });
