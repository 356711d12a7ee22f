// The speed/accuracy trade (issue 5): error against time for every method
// on one scene, against a converged path-traced reference (cached).
//
// Each method runs its main knobs: the path tracer its passes; VSL its light
// and column counts, radius scale and sample multiplier; clamped VPL its
// light count and clamp; plus unclamped VPL; progressive VSL its pass count
// (one run, measured after 1, 2, 4, ... passes). Every image is compared with the
// reference by relMSE, (x - r)^2 / (r^2 + 0.01) averaged over pixels and RGB.
// All renders sample pixel centres (one raster sample per pixel), and so
// does the reference, so the images compare pixel for pixel.
//
//   vsl-tradeoff SCENE [--res N] [--ref-spp N] [--out DIR] [--seeds S]
//                [--set full|lean] [--ref-only]
// writes DIR/tradeoff-SCENE.csv and caches the reference's two halves,
// DIR/reference-SCENE-N-SPP-{a,b}.exr (their difference measures its noise,
// the CSV's reference_relmse) and their mean, DIR/reference-SCENE-N-SPP.exr
// (cached alone, as the 128x128 ones are, it is used as it is). --ref-only
// makes the reference and stops.
#include <algorithm>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/cpu_calibration.h"
#include "core/error.h"
#include "core/image.h"
#include "core/metrics.h"
#include "core/progress.h"
#include "gpu/calibration.h"
#include "gpu/context.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "render/progressive.h"
#include "render/renderer.h"
#include "scene/builtin.h"
#include "sweep_args.h"

using namespace vsl;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Row {
  std::string method, label;
  std::uint64_t lights = 0;
  int cols = 0, spp = 0, rows = 300;
  float clamp = 0, radius_scale = 1, vsl_samples = 1;
  int seed = 1;
  double seconds = 0;
  Metrics m;
};

// label: shows the passes' progress (a reference half takes up to 25
// minutes at 512x512); empty for the sweep's own timed runs.
Image path_traced(const Scene& scene, int res, int spp, std::uint64_t seed, double* seconds,
                  const std::string& label = "") {
  const auto t = Clock::now();
  const RayScene rays(scene);
  PathTracerOptions po;
  po.width = po.height = res;
  po.spp = spp;
  po.seed = seed;
  po.pixel_positions = 1;
  Progress progress(label, spp, label.empty());
  po.on_progress = [&](int passes, int) { progress.update(passes); };
  Image img = path_trace(scene, rays, po).image;
  progress.finish();
  *seconds = since(t);
  return img;
}

Image average(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) fail("the reference's halves differ in size");
  Image m = a;
  for (std::size_t i = 0; i < m.rgba.size(); ++i) m.rgba[i] = 0.5f * (a.rgba[i] + b.rgba[i]);
  return m;
}

// The mean reference's variance in relMSE units: E[((a - b) / 2)^2] is the
// variance of (a + b) / 2 when a and b are independent and alike. Every
// relMSE measured against the reference carries it on top of its own.
double half_difference_noise(const Image& a, const Image& b, const Image& ref) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ref.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    const double d = 0.5 * (double(a.rgba[i]) - b.rgba[i]), r = ref.rgba[i];
    sum += d * d / (r * r + 0.01);
    ++n;
  }
  return n ? sum / double(n) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cornell-glossy", out_dir = "tradeoff";
    int res = 128, ref_spp = 8192, seeds = 3;
    bool lean = false, ref_only = false;
    for (sweep::Args args(argc, argv); args.next();) {
      const std::string& a = args.arg();
      if (a == "--res") res = int(args.integer(8, 8192));
      else if (a == "--ref-spp") ref_spp = int(args.integer(1, 1 << 24));
      else if (a == "--out") out_dir = args.value();
      else if (a == "--seeds") seeds = int(args.integer(1, 1000));
      else if (a == "--set") {
        const std::string v = args.value();
        if (v != "lean" && v != "full") fail("--set: '", v, "' is not lean or full");
        lean = v == "lean";
      } else if (a == "--ref-only") ref_only = true;
      else if (args.positional()) scene_name = a;
      else args.unknown();
    }
    fs::create_directories(out_dir);
    const Scene scene = load_scene(scene_name);
    const std::string stem = fs::path(scene_name).stem().string();

    // The reference, cached by scene, size and passes: two independent
    // halves, whose difference measures the reference's own noise.
    const std::string ref_stem = cat(out_dir, "/reference-", stem, "-", res, "-", ref_spp);
    const std::string half_a = ref_stem + "-a.exr", half_b = ref_stem + "-b.exr";
    Image ref;
    double ref_noise = -1.0;  // unknown (a single cached reference)
    if (fs::exists(half_a) && fs::exists(half_b)) {
      const Image a = read_exr(half_a), b = read_exr(half_b);
      ref = average(a, b);
      ref_noise = half_difference_noise(a, b, ref);
      if (!fs::exists(ref_stem + ".exr")) write_exr(ref_stem + ".exr", ref, {{"vsl:scene", scene_name}});
      std::fprintf(stderr, "reference: %s, %s (cached)\n", half_a.c_str(), half_b.c_str());
    } else if (fs::exists(ref_stem + ".exr")) {
      ref = read_exr(ref_stem + ".exr");
      std::fprintf(stderr, "reference: %s.exr (cached)\n", ref_stem.c_str());
    } else {
      if (ref_spp < 2) fail("--ref-spp ", ref_spp, ": the reference needs two halves");
      double ta = 0, tb = 0;
      std::fprintf(stderr, "reference: path tracing 2 x %d passes at %dx%d...\n", ref_spp / 2, res, res);
      const Image a = path_traced(scene, res, ref_spp / 2, 987654321, &ta, "reference: first half");
      write_exr(half_a, a, {{"vsl:scene", scene_name}, {"vsl:passes", std::to_string(ref_spp / 2)}});
      const Image b = path_traced(scene, res, ref_spp / 2, 123456789, &tb, "reference: second half");
      write_exr(half_b, b, {{"vsl:scene", scene_name}, {"vsl:passes", std::to_string(ref_spp / 2)}});
      ref = average(a, b);
      ref_noise = half_difference_noise(a, b, ref);
      // The mean too, for `vsl compare` (tools/budget_eval.py).
      write_exr(ref_stem + ".exr", ref, {{"vsl:scene", scene_name}, {"vsl:passes", std::to_string(ref_spp)}});
      std::fprintf(stderr, "reference: %.1f s\n", ta + tb);
    }
    if (ref_noise >= 0) std::fprintf(stderr, "reference: its own noise, relMSE %.5f\n", ref_noise);
    if (ref_only) return 0;

    std::vector<Row> rows;
    auto report = [&](const Row& r) {
      rows.push_back(r);
      std::fprintf(stderr, "%-12s %-28s %8.2f s  relMSE %.5f  energy %.3f\n", r.method.c_str(), r.label.c_str(), r.seconds,
                   r.m.relmse, r.m.luminance_ratio);
    };
    // Path tracer: its passes.
    // The lean set (for 512x512, where the full one takes an hour a scene):
    // the path tracer to 256 passes (its 1/n is measured, not assumed), and
    // the configurations that bound each method's curve.
    const std::vector<int> pt_spp = lean ? std::vector<int>{1, 4, 16, 64, 256} : std::vector<int>{1, 4, 16, 64, 256, 1024};
    for (int spp : pt_spp)
      for (int s = 1; s <= seeds; ++s) {
        Row r;
        r.method = "pt";
        r.label = cat("spp ", spp);
        r.spp = spp;
        r.seed = s;
        const Image img = path_traced(scene, res, spp, std::uint64_t(s), &r.seconds);
        r.m = compare_images(img, ref, 0.01);
        report(r);
      }
    // The many-light methods on the GPU.
    ContextOptions co;
    co.quiet = true;
    Context ctx(co);
    // The machine's units (the budget's cost model is fitted in them,
    // render/budget.h): measured beside each configuration, the CSV gets
    // their medians. One sample right after the path tracer read 6.9 ns
    // where the rest of the hour gave 4.4.
    std::vector<double> gpu_samples, cpu_samples;
    auto calibrate_here = [&] {
      gpu_samples.push_back(calibrate(ctx).ns_per_sample);
      cpu_samples.push_back(run_cpu_calibration().ns_per_sample);
    };
    struct Knobs {
      Method method;
      std::uint64_t lights;
      int cols;
      float clamp, radius_scale, vsl_samples;
    };
    const Knobs knobs[] = {
        {Method::Vsl, 1000, 100, 0, 1, 1},     {Method::Vsl, 2500, 300, 0, 1, 1},
        {Method::Vsl, 10000, 300, 0, 1, 1},    {Method::Vsl, 10000, 1000, 0, 1, 1},
        {Method::Vsl, 40000, 1000, 0, 1, 1},   {Method::Vsl, 10000, 300, 0, 0.5f, 1},
        {Method::Vsl, 10000, 300, 0, 2, 1},    {Method::Vsl, 10000, 300, 0, 1, 2},
        {Method::Vsl, 10000, 300, 0, 3, 1},    {Method::Vsl, 10000, 300, 0, 4, 1},
        {Method::Vsl, 2500, 300, 0, 2, 1},     {Method::Vsl, 40000, 1000, 0, 2, 1},
        {Method::Vsl, 40000, 1000, 0, 4, 1},   {Method::Vsl, 10000, 1000, 0, 2, 1},
        {Method::VplClamped, 2500, 300, 0.01f, 1, 1}, {Method::VplClamped, 10000, 300, 0.01f, 1, 1},
        {Method::VplClamped, 10000, 300, 0.1f, 1, 1}, {Method::VplClamped, 40000, 1000, 0.01f, 1, 1},
        {Method::Vpl, 10000, 300, 0, 1, 1},    {Method::Vpl, 40000, 1000, 0, 1, 1},
    };
    const Knobs lean_knobs[] = {
        {Method::Vsl, 1000, 100, 0, 1, 1},    {Method::Vsl, 2500, 300, 0, 1, 1},
        {Method::Vsl, 10000, 300, 0, 1, 1},   {Method::Vsl, 10000, 300, 0, 2, 1},
        {Method::Vsl, 10000, 1000, 0, 2, 1},  {Method::Vsl, 40000, 1000, 0, 2, 1},
        {Method::VplClamped, 10000, 300, 0.01f, 1, 1}, {Method::VplClamped, 40000, 1000, 0.01f, 1, 1},
        {Method::Vpl, 10000, 300, 0, 1, 1},
    };
    const auto knob_set = lean ? std::vector<Knobs>(std::begin(lean_knobs), std::end(lean_knobs))
                               : std::vector<Knobs>(std::begin(knobs), std::end(knobs));
    for (const Knobs& k : knob_set) {
      calibrate_here();
      for (int s = 1; s <= seeds; ++s) {
        RenderSettings rs;
        rs.width = rs.height = res;
        rs.quiet = true;
        rs.method = k.method;
        rs.lights = k.lights;
        rs.cols = k.cols;
        rs.clamp = k.clamp;
        rs.radius_scale = k.radius_scale;
        rs.vsl_samples = k.vsl_samples;
        rs.seed = rs.cluster_seed = std::uint64_t(s);
        const auto t = Clock::now();
        const RenderResult out = render(ctx, scene, rs);
        Row r;
        r.seconds = since(t);
        r.method = method_name(k.method);
        r.lights = k.lights;
        r.cols = k.cols;
        r.clamp = k.clamp;
        r.radius_scale = k.radius_scale;
        r.vsl_samples = k.vsl_samples;
        r.seed = s;
        r.label = cat(k.lights, " lights, ", k.cols, " cols");
        if (k.method == Method::VplClamped) r.label += cat(", clamp ", k.clamp);
        if (k.method == Method::Vsl) r.label += cat(", radius scale ", k.radius_scale);
        if (k.vsl_samples != 1) r.label += cat(", samples x", k.vsl_samples);
        r.m = compare_images(out.image, ref, 0.01);
        report(r);
      }
    }

    // Progressive VSL: one run per seed, its running mean measured at
    // powers of two (the comparison's own time left out).
    struct Pass {
      std::uint64_t lights;
      int cols;
      float radius_scale;
    };
    const std::vector<Pass> passes = lean ? std::vector<Pass>{{2500, 300, 2.0f}}
                                          : std::vector<Pass>{{1000, 100, 2.0f}, {2500, 300, 2.0f}};
    for (const Pass& k : passes)
      for (int s = 1; s <= seeds; ++s) {
        calibrate_here();
        RenderSettings rs;
        rs.width = rs.height = res;
        rs.quiet = true;
        rs.method = Method::VslProgressive;
        rs.lights = k.lights;
        rs.cols = k.cols;
        rs.radius_scale = k.radius_scale;
        rs.pixel_centres = true;  // as the reference
        rs.spp = 16;
        rs.checkpoint = 1;
        rs.seed = rs.cluster_seed = std::uint64_t(s) * 1000;  // its passes take seed + i
        Renderer renderer(&ctx, scene);
        const auto t = Clock::now();
        double excluded = 0.0;
        RenderHooks hooks;
        hooks.on_checkpoint = [&](const Image& img, int n) {
          if (n & (n - 1)) return;
          const auto tc = Clock::now();
          Row r;
          r.seconds = since(t) - excluded;
          r.method = "vsl-progressive";
          r.lights = k.lights;
          r.cols = k.cols;
          r.spp = n;
          r.radius_scale = k.radius_scale;
          r.seed = s;
          r.label = cat(k.lights, " lights, ", k.cols, " cols, radius scale ", k.radius_scale, ", ", n, " passes");
          r.m = compare_images(img, ref, 0.01);
          report(r);
          excluded += since(tc);
        };
        renderer.render(rs, hooks);
      }

    const double gpu_ns = median(gpu_samples), cpu_ns = median(cpu_samples);
    std::string csv = "scene,method,label,lights,cols,rows,spp,clamp,radius_scale,vsl_samples,seed,seconds,relmse,rmse,"
                      "smape,luminance_ratio,pixels,triangles,gpu_calibration_ns,cpu_calibration_ns,threads,device,"
                      "reference_relmse\n";
    for (const Row& r : rows)
      csv += cat(stem, ",", r.method, ",\"", r.label, "\",", r.lights, ",", r.cols, ",", r.rows, ",", r.spp, ",", r.clamp,
                 ",", r.radius_scale, ",", r.vsl_samples, ",", r.seed, ",", r.seconds, ",", r.m.relmse, ",", r.m.rmse, ",",
                 r.m.smape, ",", r.m.luminance_ratio, ",", res * res, ",", scene.triangle_count(), ",", gpu_ns, ",",
                 cpu_ns, ",", std::thread::hardware_concurrency(), ",\"", ctx.device_name(), "\",",
                 ref_noise >= 0 ? cat(ref_noise) : std::string(), "\n");
    const std::string csv_path = cat(out_dir, "/tradeoff-", stem, ".csv");
    write_text_file(csv_path, csv);  // atomically
    std::printf("wrote %s\n", csv_path.c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "vsl-tradeoff: error: %s\n", e.what());
    return 1;
  }
}
