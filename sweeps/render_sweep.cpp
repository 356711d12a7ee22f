// Error against time for the many-light renderer's main knobs, to choose
// its defaults (issue 4: "aiming at the best accuracy per second").
//
// The reference is a brute-force VSL render (every light a column) with
// --ref-lights lights: the method's own converged answer at that size, so
// this measures what MRCS and the light count cost, not the VSL's bias
// against ground truth (the path tracer's job). Error: relMSE,
// (x - r)^2 / (r^2 + 0.01) averaged over pixels and RGB, mean of --seeds
// independent light sets. Time: GPU stages + host stages of one render.
//
//   vsl-render-sweep [SCENE] [--res N] [--ref-lights N] [--seeds S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/metrics.h"
#include "gpu/context.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "sweep_args.h"

using namespace vsl;

namespace {

// The median over pixels of the relative squared error: robust to the rare
// heavily weighted representative that dominates a mean.
double median_rel_se(const Image& a, const Image& r) {
  std::vector<double> e;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    double s = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = double(a.rgba[i + c]) - r.rgba[i + c];
      s += d * d / (double(r.rgba[i + c]) * r.rgba[i + c] + 0.01) / 3.0;
    }
    e.push_back(s);
  }
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  return e[e.size() / 2];
}

double seconds(const RenderStats& st) {
  double t = 0.0;
  for (const auto& [n, v] : st.stage_seconds) t += v;
  for (const auto& [n, v] : st.host_seconds) t += v;
  return t;
}

struct Config {
  std::uint64_t lights;
  int cols;
  float vsl_samples;
  float mix = 0.05f;
  int rows = 300;
};

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cornell-glossy";
    int res = 128, seeds = 2;
    std::uint64_t ref_lights = 20000;
    for (sweep::Args args(argc, argv); args.next();) {
      const std::string& a = args.arg();
      if (a == "--res") res = int(args.integer(8, 8192));
      else if (a == "--ref-lights") ref_lights = std::uint64_t(args.integer(1, 100000000));
      else if (a == "--seeds") seeds = int(args.integer(1, 1000));
      else if (args.positional()) scene_name = a;
      else args.unknown();
    }
    const Scene scene = load_scene(scene_name);
    ContextOptions co;
    co.quiet = true;
    Context ctx(co);
    Renderer renderer(&ctx, scene);  // the scene's BVH, GPU scene and G-buffer, built once for the sweep
    RenderSettings base;
    base.width = base.height = res;
    base.quiet = true;

    RenderSettings rs = base;
    rs.lights = ref_lights;
    rs.cols = 0;
    rs.seed = 1000;
    const auto t0 = std::chrono::steady_clock::now();
    const RenderResult ref = renderer.render(rs);
    std::printf("scene %s at %dx%d on %s; reference: brute-force VSL, %llu lights, %.1f s\n", scene_name.c_str(), res,
                res, ctx.device_name().c_str(), (unsigned long long)ref_lights,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());

    const Config configs[] = {{10000, 100, 1.0f},        {10000, 300, 1.0f},        {10000, 1000, 1.0f},
                              {2500, 300, 1.0f},         {40000, 300, 1.0f},        {10000, 300, 0.5f},
                              {10000, 300, 2.0f},        {10000, 300, 1.0f, 0.0f},  {10000, 300, 1.0f, 0.01f},
                              {10000, 300, 1.0f, 0.2f},  {10000, 300, 1.0f, 0.05f, 100},
                              {10000, 300, 1.0f, 0.05f, 1000}, {10000, 300, 1.0f, 0.05f, 3000},
                              {10000, 1000, 1.0f, 0.05f, 1000}, {10000, 300, 0.25f}};
    std::printf("  lights  rows  cols  vsl-samples   mix    relMSE   median-relSE   seconds   relMSE*seconds\n");
    for (const Config& c : configs) {
      double err = 0.0, sec = 0.0, med = 0.0;
      for (int s = 1; s <= seeds; ++s) {
        RenderSettings r = base;
        r.lights = c.lights;
        r.cols = c.cols;
        r.vsl_samples = c.vsl_samples;
        r.mrcs_uniform_mix = c.mix;
        r.rows = c.rows;
        r.seed = r.cluster_seed = std::uint64_t(s);
        const RenderResult out = renderer.render(r);
        err += compare_images(out.image, ref.image, 0.01).relmse / seeds;
        med += median_rel_se(out.image, ref.image) / seeds;
        sec += seconds(out.stats) / seeds;
      }
      std::printf("%8llu %5d %5d %12.2f %6.2f   %.5f   %.5f   %8.2f   %.5f\n", (unsigned long long)c.lights, c.rows,
                  c.cols, c.vsl_samples, c.mix, err, med, sec, err * sec);
      std::fflush(stdout);
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "vsl-render-sweep: error: %s\n", e.what());
    return 1;
  }
}
