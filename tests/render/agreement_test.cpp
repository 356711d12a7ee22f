// The estimators agree (issue 12). The path tracer and brute-force
// unclamped VPLs are both unbiased estimators of one image, so on every
// shipped scene and on scenes built to attack the renderer (a thin shelf, a
// zero-thickness room lit by a sun through its window, surfaces seen and lit
// from behind, a point light next to a ceiling) their means over the image
// and its quadrants must agree within a bound derived from both estimators'
// measured noise: 4 standard errors of the difference, over independent runs.
// The VPLs here are gathered on the CPU with ray-traced visibility (20 runs:
// their splotches are heavy-tailed, and a few runs miss the rare bright ones);
// two more checks tie the GPU renderer to them:
//   - VSLs (brute force, 4 runs, the same code on the CPU) stay within each
//     scene's stated bias bound of the VPLs: the spheres' blur (README,
//     "What the estimators leave out");
//   - on one light set with the same sample streams, the GPU's VSL image
//     equals the CPU's but for shadow-map visibility: within its stated bound.
// This catches a light that leaks, energy a shadow ray loses, and a feature
// only one estimator has.
#include <chrono>
#include <cstdio>
#include <functional>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "scene/builtin.h"
#include "support/adversarial_scenes.h"
#include "support/cpu_many_light.h"
#include "support/agreement.h"
#include "support/estimators.h"
#include "render/background.h"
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
const int kVplRuns = 20;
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

Scene with_sky(Scene s, glm::vec3 sky) {
  s.environment = Environment::uniform(sky);
  return s;
}

// The bounds are for this test's light counts and 128-texel shadow faces:
// both biases shrink as lights are added and texels shrink (docs/consistency.md
// has them at the defaults). Measured, region by region: the path tracer
// within 0.94-1.06 of the VPLs (0.84-1.03 next to the point light, where
// the path tracer's own noise is 5%); the VSL within 0.88-1.02 of the VPLs
// on the shipped scenes (the Cornell boxes' block bases and creases, and
// the kitchen, lose most) and 0.67-0.80 in the sun room (few lights indoors,
// wide spheres); the GPU within 2% of rays but where texels matter:
// tableau's contact shadows (7%, 2% at 256 texels), hall's seats (4%), the
// sun room's zero-thickness junctions (27%: model walls with thickness, as
// the kitchen does).
std::vector<Case> cases() {
  //        name                 scene                               size spp  lights  vsl  visibility
  return {
      {"cornell", [] { return shipped("cornell"); }, 24, 64, 1500, 0.22},
      {"cornell_glossy", [] { return shipped("cornell-glossy"); }, 24, 64, 1500, 0.22},
      {"tableau", [] { return shipped("tableau"); }, 24, 64, 1500, 0.25, 0.12},
      {"hall", [] { return shipped("hall"); }, 20, 64, 1500, 0.15, 0.06},
      {"furnace", [] { return shipped("furnace"); }, 12, 32, 1500, 0.05},
      {"kitchen", [] { return shipped("kitchen"); }, 20, 128, 2000, 0.2},
      {"thin_shelf", [] { return test::thin_shelf_scene(false); }, 24, 64, 1500, 0.05},
      {"under_thin_shelf", [] { return test::thin_shelf_scene(true); }, 16, 128, 1500, 0.1},
      {"sun_room", [] { return test::sun_room_scene(); }, 24, 128, 2500, 0.45, 0.35},
      {"backface", [] { return test::backface_scene(); }, 16, 16, 500, 0.02},
      {"point_near_ceiling", [] { return test::point_near_ceiling_scene(); }, 24, 64, 1500, 0.15},
      {"cornell_under_sky", [] { return with_sky(shipped("cornell"), {0.5f, 0.6f, 0.7f}); }, 24, 64, 1500, 0.22},
      {"gallery", [] { return shipped("gallery"); }, 24, 64, 1500, 0.2},
      {"curved_room", [] { return test::curved_room_scene(); }, 24, 64, 1500, 0.2},
  };
}

class Agreement : public ::testing::TestWithParam<Case> {};

// gtest names a failing case by this, not by the struct's bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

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
  s.light_shadow_resolution = 128;
  const std::vector<Region> rs = regions();

  using Clock = std::chrono::steady_clock;
  auto t = Clock::now();
  auto lap = [&t] {
    const double d = std::chrono::duration<double>(Clock::now() - t).count();
    t = Clock::now();
    return d;
  };
  const std::vector<Estimate> pt = test::region_estimates(test::pt_runs(scene, s, kPtRuns, c.pt_spp), rs);
  const double t_pt = lap();
  const std::vector<Estimate> vpl = test::region_estimates(test::cpu_vpl_runs(scene, s, kVplRuns), rs);
  const double t_vpl = lap();

  std::vector<Image> vsl_runs;
  std::vector<shader::VslLight> first_set;
  for (int k = 1; k <= kVslRuns; ++k) {
    s.seed = std::uint64_t(k);
    std::vector<shader::VslLight> lights = make_virtual_lights(scene, s);
    vsl_runs.push_back(test::cpu_many_light(scene, rays, lights, Method::Vsl, c.size, c.size, std::uint32_t(k)));
    if (k == 1) first_set = std::move(lights);
  }
  const std::vector<Estimate> vsl = test::region_estimates(vsl_runs, rs);
  const double t_vsl = lap();

  // The GPU renderer on the first light set, with the same sample streams.
  auto ctx = test::make_test_context();
  s.method = Method::Vsl;
  s.seed = s.cluster_seed = 1;
  Image gpu_vsl = render_lights(*ctx, scene, s, first_set).image;
  add_environment_background(gpu_vsl, scene, s);  // as render() does
  std::printf("Agreement %s: seconds: path tracer %.1f, CPU VPL %.1f, CPU VSL %.1f, GPU VSL %.1f\n", c.name.c_str(),
              t_pt, t_vpl, t_vsl, lap());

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
    const Estimate cpu{test::region_mean(vsl_runs[0], rs[i]), 0.0, 1};
    const Estimate gpu{test::region_mean(gpu_vsl, rs[i]), 0.0, 1};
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

// Issue 12, finding 2: the thin double-sided shelf under the lamp casts a
// full shadow at every radius scale. Its underside sees only what the floor
// reflects up to it; the spheres of the lights on its top, a float ULP
// away and facing the other way, must not reach it however wide they are.
TEST(Agreement, ThinShelfShadowsAtEveryRadius) {
  const Scene scene = test::thin_shelf_scene(true);
  RenderSettings s;
  s.width = s.height = 16;
  s.quiet = true;
  s.lights = 1500;
  s.cols = 0;
  s.light_shadow_resolution = 128;
  const double pt = test::region_estimates(test::pt_runs(scene, s, 2, 256), {test::whole_image()})[0].mean;
  auto ctx = test::make_test_context();
  s.method = Method::Vsl;
  for (float scale : {0.5f, 1.0f, 2.0f, 4.0f, 8.0f}) {
    s.radius_scale = scale;
    const double vsl = test::region_mean(render(*ctx, scene, s).image, test::whole_image());
    std::printf("under the thin shelf: radius scale %g: VSL %.5f, path tracer %.5f (ratio %.2f)\n", scale, vsl, pt,
                vsl / pt);
    EXPECT_LT(vsl, 1.3 * pt) << "radius scale " << scale << ": light leaks under the shelf";
    EXPECT_GT(vsl, 0.3 * pt) << "radius scale " << scale;
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}
