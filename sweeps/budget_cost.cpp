// What a --budget VSL pass costs (issue 15): each of the budget model's pass
// configurations (render/budget_model.h) rendered as progressive passes on
// one scene at one resolution, timed pass by pass, with the machine's GPU
// and CPU calibration measured beside each. tools/fit_budget.py fits the
// model's cost terms to these at two resolutions, which sets the per-pixel
// column cost apart from the per-column one (at one resolution they are
// nearly collinear). No reference and no error: time only.
//
//   vsl-budget-cost SCENE [--res N] [--passes P] [--out DIR]
// writes DIR/cost-SCENE-N.csv, one row per pass, with the probe's seconds
// per (row, light) that --budget measures before the passes; the first pass
// of each configuration also sets up what the later passes reuse
// (fit_budget.py fits the passes to the others, the setup to its excess).
//   vsl-budget-cost SCENE --pilot P [--out DIR]
// writes DIR/pilot-SCENE.csv instead: the VSL pilot's P (render/budget.h,
// vsl_pilot_variance) from all P passes, its expectation for the error
// fit, and from each disjoint run of the passes --budget takes (and of 4),
// its spread.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "core/cpu_calibration.h"
#include "core/error.h"
#include "gpu/calibration.h"
#include "gpu/context.h"
#include "render/budget.h"
#include "render/budget_model.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "sweep_args.h"

using namespace vsl;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cornell-glossy", out_dir = "budget-cost";
    int res = 128, passes = 3, pilot = 0;
    for (sweep::Args args(argc, argv); args.next();) {
      const std::string& a = args.arg();
      if (a == "--res") res = int(args.integer(8, 4096));
      else if (a == "--passes") passes = int(args.integer(2, 100));  // the first is dropped
      else if (a == "--out") out_dir = args.value();
      else if (a == "--pilot") pilot = int(args.integer(2, 1000));
      else if (args.positional()) scene_name = a;
      else args.unknown();
    }
    fs::create_directories(out_dir);
    const Scene scene = load_scene(scene_name);
    const std::string stem = fs::path(scene_name).stem().string();
    ContextOptions co;
    co.quiet = true;
    Context ctx(co);
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    if (pilot > 0) {
      RenderSettings rs;  // --budget's base at the sweep's 128x128
      rs.width = rs.height = 128;
      rs.quiet = true;
      Renderer renderer(&ctx, scene);
      const auto t = std::chrono::steady_clock::now();
      const std::vector<Image> images = vsl_pilot_images(renderer, rs, pilot);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      const double p = relative_pass_variance(images);
      // seconds_per_pass: the mean, the first pass's pipeline builds included.
      std::string csv = "scene,passes,vsl_pass_variance,seconds_per_pass,device\n";
      // --budget's 2 passes, and 4 for comparison (docs/budget-model.md).
      for (std::size_t n : {std::size_t(pilot), std::size_t(budget_model::kVslPilotPasses), std::size_t(4)})
        for (std::size_t i = 0; i + n <= images.size(); i += n) {
          const std::vector<Image> run(images.begin() + std::ptrdiff_t(i), images.begin() + std::ptrdiff_t(i + n));
          csv += cat(stem, ",", n, ",", relative_pass_variance(run), ",", s / pilot, ",\"", ctx.device_name(), "\"\n");
        }
      const std::string path = cat(out_dir, "/pilot-", stem, ".csv");
      write_text_file(path, csv);
      std::printf("%s: the VSL pilot's P %.4g from %d passes (%.1f s); wrote %s\n", stem.c_str(), p, pilot, s,
                  path.c_str());
      return 0;
    }

    std::string csv = "scene,lights,rows,cols,pixels,triangles,pass,seconds,gpu_calibration_ns,cpu_calibration_ns,"
                      "row_light_seconds,threads,device\n";
    for (const budget_model::VslPass& v : budget_model::kVslPasses) {
      // The units beside each configuration: the machine's speed drifts.
      const double gpu_ns = calibrate(ctx).ns_per_sample;
      const double cpu_ns = run_cpu_calibration().ns_per_sample;
      RenderSettings rs;  // what --budget keeps of the defaults
      rs.width = rs.height = res;
      rs.quiet = true;
      rs.method = Method::VslProgressive;
      rs.lights = v.lights, rs.rows = v.rows, rs.cols = v.cols;
      rs.spp = passes;
      Renderer renderer(&ctx, scene);
      // As --budget plans: the probe times the rows and builds the pipelines.
      const double row_light = probe_row_light_seconds(renderer, rs);
      using Clock = std::chrono::steady_clock;
      auto last = Clock::now();
      RenderHooks hooks;
      hooks.on_progress = [&](int n, int) {
        const auto now = Clock::now();
        const double s = std::chrono::duration<double>(now - last).count();
        last = now;
        std::fprintf(stderr, "%s %dx%d: %llu lights, %d rows, %d cols, pass %d: %.3f s\n", stem.c_str(), res, res,
                     static_cast<unsigned long long>(v.lights), v.rows, v.cols, n, s);
        csv += cat(stem, ",", v.lights, ",", v.rows, ",", v.cols, ",", res * res, ",", scene.triangle_count(), ",", n,
                   ",", s, ",", gpu_ns, ",", cpu_ns, ",", row_light, ",", threads, ",\"", ctx.device_name(), "\"\n");
      };
      renderer.render(rs, hooks);
    }
    const std::string csv_path = cat(out_dir, "/cost-", stem, "-", res, ".csv");
    write_text_file(csv_path, csv);  // atomically
    std::printf("wrote %s\n", csv_path.c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "vsl-budget-cost: error: %s\n", e.what());
    return 1;
  }
}
