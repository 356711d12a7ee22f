#include "bench/cases.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "bench/bench_scene.h"
#include "core/error.h"
#include "core/random.h"
#include "host/mrcs.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "scene/subdivide.h"

namespace vsl {

namespace {

using benchmark::State;

RenderSettings base_settings(int res) {
  RenderSettings s;
  s.quiet = true;
  s.width = s.height = res;
  s.cols = 0;  // brute force: every light is a column
  s.spp = 1;
  return s;
}

// Light batches of `per_batch` hemicubes (6 layers each with the stride workaround).
std::size_t budget_for(int per_batch, int shadow_res) {
  return std::size_t(per_batch) * 6 * std::size_t(shadow_res) * shadow_res * 4;
}

const char* method_label(Method m) { return method_name(m); }

// Runs the state's iterations of render_lights, each timed by the GPU
// timestamps of `stage`; returns the mean seconds per iteration (0 after an
// error, which is reported through the state) and the last stats.
// A host stage (host_seconds) is timed by its wall clock instead.
double stage_time(const RenderStats& stats, const char* stage) {
  const double host = stats.host_time(stage);
  return host > 0.0 ? host : stats.time(stage);
}

double time_stage(State& st, Context& ctx, const Scene& scene, const RenderSettings& s,
                  const std::vector<shader::VslLight>& lights, const char* stage, RenderStats* last = nullptr) {
  double total = 0.0;
  for (auto _ : st) {
    RenderResult r = render_lights(ctx, scene, s, lights);
    const double t = stage_time(r.stats, stage);
    if (!(t > 0.0)) {
      st.SkipWithError((std::string("no GPU time for the ") + stage + " stage (timestamps unsupported?)").c_str());
      return 0.0;
    }
    st.SetIterationTime(t);
    total += t;
    if (last) *last = std::move(r.stats);
  }
  return total / double(std::max<benchmark::IterationCount>(st.iterations(), 1));
}

struct ColumnCase {
  std::string name;
  ColumnsPass pass = RenderSettings{}.columns_pass;
  PlaneMaterial material;
  Method method = Method::Vsl;
  int lights = 16, res = 64, per_batch = 64;
  float radius = 0.3f, multiplier = 1.0f;
};

void add_column_case(Context& ctx, const BenchConfig& cfg, const ColumnCase& c) {
  benchmark::RegisterBenchmark(c.name.c_str(), [&ctx, cfg, c](State& st) {
    const Scene plane = bench_plane(c.material);
    const auto lights = bench_lights(plane, c.lights, c.radius);
    RenderSettings s = base_settings(c.res);
    s.method = c.method;
    s.vsl_samples = c.multiplier;
    s.columns_pass = c.pass;
    s.shadow_memory = budget_for(c.per_batch, s.light_shadow_resolution);
    const ShadingWork work = shading_work(plane, lights, c.res, c.res, c.method, c.multiplier);
    const double per = time_stage(st, ctx, plane, s, lights, "columns");
    const double ns_sample = per * 1e9 / double(std::max<std::uint64_t>(work.samples, 1));
    st.counters["pixels"] = double(c.res) * c.res;
    st.counters["lights"] = c.lights;
    st.counters["samples"] = double(work.samples);
    st.counters["mis_fraction"] = work.samples ? double(work.mis_samples) / double(work.samples) : 0.0;
    st.counters["lights_per_batch"] = std::min(c.lights, c.per_batch);
    st.counters["ns_per_sample"] = ns_sample;
    st.counters["ns_per_pair"] = per * 1e9 / double(std::max<std::uint64_t>(work.pairs, 1));
    st.counters["ratio_to_calibration"] = ns_sample / cfg.calibration.ns_per_sample;
  })->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 3);
}

void add_shadow_case(Context& ctx, const BenchConfig& cfg, int res, int per_batch, int cells) {
  const std::string name = "shadow_maps/res:" + std::to_string(res) + "/batch:" + std::to_string(per_batch) +
                           "/triangles:" + std::to_string(2 * cells * cells);
  benchmark::RegisterBenchmark(name.c_str(), [&ctx, res, per_batch, cells](State& st) {
    const Scene plane = bench_plane({}, cells);
    const auto lights = bench_lights(plane, 2 * per_batch, 0.3f);
    RenderSettings s = base_settings(8);  // shading a few pixels: the maps dominate
    s.light_shadow_resolution = res;
    s.shadow_memory = budget_for(per_batch, res);
    RenderStats last;
    const double per = time_stage(st, ctx, plane, s, lights, "shadow_maps", &last);
    const std::size_t maps = last.shadow_maps;
    st.counters["shadow_maps"] = double(maps);
    st.counters["lights"] = double(lights.size());
    st.counters["pixels"] = double(maps) * res * res;  // texels rendered
    st.counters["triangles"] = double(plane.triangle_count());
    st.counters["shadow_maps_per_second"] = per > 0.0 ? double(maps) / per : 0.0;
    st.counters["ns_per_triangle_view"] = per * 1e9 / double(std::max<std::size_t>(maps * plane.triangle_count(), 1));
  })->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 3);
}

void add_rows_case(Context& ctx, const BenchConfig& cfg, RowsDevice device, int n_lights, int rows) {
  const std::string name = std::string("rows/") + (device == RowsDevice::Host ? "host" : "gpu") +
                           "/lights:" + std::to_string(n_lights) + "/rows:" + std::to_string(rows);
  benchmark::RegisterBenchmark(name.c_str(), [&ctx, device, n_lights, rows](State& st) {
    const Scene plane = bench_plane({});
    const auto lights = bench_lights(plane, n_lights, 0.3f);
    RenderSettings s = base_settings(64);
    s.rows = rows;
    s.cols = 8;
    s.rows_device = device;
    const double per = time_stage(st, ctx, plane, s, lights, "rows");
    st.counters["rows"] = rows;
    st.counters["pixels"] = rows;  // one sampled pixel per row
    st.counters["lights"] = n_lights;
    st.counters["ns_per_entry"] = per * 1e9 / (double(rows) * n_lights);
  })->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 3);
}

// Shadow maps against triangle count on one scene: the tableau split to
// `triangles` (scene/subdivide.h, the same surfaces), 64 representatives'
// maps at 256^2, in three configurations: every triangle into every view
// (the first round's renderer), culled per view, culled and simplified
// (the defaults).
void add_scale_case(Context& ctx, std::size_t triangles, const char* config) {
  const std::string name = "scale/tableau/triangles:" + std::to_string(triangles) + "/shadows:" + config;
  benchmark::RegisterBenchmark(name.c_str(), [&ctx, triangles, config](State& st) {
    Scene scene = load_scene("tableau");
    subdivide(scene, triangles);
    RenderSettings s = base_settings(64);
    s.lights = 3000;
    s.rows = 100;
    s.cols = 64;
    const std::string c = config;
    s.shadow_cull = c != "all";
    if (c != "simplified") s.shadow_simplify = 0.0f;
    const auto lights = make_virtual_lights(scene, s);
    RenderStats last;
    const double per = time_stage(st, ctx, scene, s, lights, "shadow_maps", &last);
    st.counters["triangles"] = double(scene.triangle_count());
    st.counters["shadow_maps"] = double(last.shadow_maps);
    st.counters["ms_per_view"] = last.shadow_maps ? per * 1e3 / double(last.shadow_maps) : 0.0;
    st.counters["triangles_per_view"] = last.shadow_maps ? double(last.shadow_triangles) / double(last.shadow_maps) : 0.0;
  })->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
}

void add_host_cases(const BenchConfig& cfg) {
  // Clustering: the default (half sampling, half splitting), and pure
  // splitting / pure sampling for comparison (full set only).
  struct ClusterCase {
    std::uint32_t lights;
    float sampled;
  };
  const std::vector<ClusterCase> clusterings =
      cfg.quick ? std::vector<ClusterCase>{{10000, 0.5f}}
                : std::vector<ClusterCase>{{10000, 0.5f}, {100000, 0.5f}, {100000, 0.0f}, {100000, 1.0f}};
  for (const ClusterCase cc : clusterings) {
    const std::uint32_t lights = cc.lights, rows = 300, clusters = 300;
    const std::string name = "clustering/lights:" + std::to_string(lights) + "/rows:" + std::to_string(rows) +
                             "/clusters:" + std::to_string(clusters) + "/sampled:" + std::to_string(cc.sampled).substr(0, 3);
    benchmark::RegisterBenchmark(name.c_str(), [cc, rows, clusters](State& st) {
      ReducedMatrix m;
      m.rows = rows;
      m.cols = cc.lights;
      m.rgb.resize(std::size_t(rows) * cc.lights);
      Pcg32 rng(3, 1);
      // Heavy-tailed columns, as real reduced matrices are.
      for (auto& v : m.rgb) v = glm::vec3(std::pow(rng.uniform(), 4.0f));
      ClusterOptions o;
      o.clusters = clusters;
      o.sampled_fraction = cc.sampled;
      for (auto _ : st) benchmark::DoNotOptimize(cluster_lights(m, o));
      st.counters["lights"] = cc.lights;
      st.counters["lights_per_second"] = benchmark::Counter(double(cc.lights), benchmark::Counter::kIsIterationInvariantRate);
    })->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 5);
  }
  for (const std::uint64_t n : cfg.quick ? std::vector<std::uint64_t>{10000} : std::vector<std::uint64_t>{10000, 100000, 1000000}) {
    const std::string name = "lights/trace_and_radius/cornell-glossy/lights:" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [n](State& st) {
      const Scene scene = load_scene("cornell-glossy");
      RenderSettings s;
      s.lights = n;
      s.quiet = true;
      std::size_t made = 0;
      for (auto _ : st) made = make_virtual_lights(scene, s).size();
      st.counters["lights"] = double(made);
      st.counters["lights_per_second"] = benchmark::Counter(double(made), benchmark::Counter::kIsIterationInvariantRate);
    })->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 3);
  }
  for (const char* scene_name : cfg.quick ? std::vector<const char*>{"cornell-glossy"}
                                          : std::vector<const char*>{"cornell", "cornell-glossy", "tableau", "hall", "furnace"}) {
    const int res = cfg.quick ? 64 : 128;
    const std::string name = std::string("pt/") + scene_name + "/res:" + std::to_string(res);
    benchmark::RegisterBenchmark(name.c_str(), [scene_name, res](State& st) {
      const Scene scene = load_scene(scene_name);
      const RayScene rays(scene);
      PathTracerOptions o;
      o.width = o.height = res;
      o.spp = 4;
      std::uint64_t paths = 0, n_rays = 0;
      for (auto _ : st) {
        const PathTraceResult r = path_trace(scene, rays, o);
        paths += r.paths;
        n_rays += r.rays;
      }
      st.counters["paths_per_second"] = benchmark::Counter(double(paths), benchmark::Counter::kIsRate);
      st.counters["rays_per_second"] = benchmark::Counter(double(n_rays), benchmark::Counter::kIsRate);
    })->Unit(benchmark::kMillisecond)->Iterations(cfg.quick ? 1 : 3);
  }
}

}  // namespace

void register_cases(Context& ctx, const BenchConfig& cfg) {
  const int iterations = cfg.quick ? 1 : 5;
  const bool quick = cfg.quick;
  benchmark::RegisterBenchmark("calibration/fma288_gather1", [&ctx, quick](State& st) {
    Calibration c;
    for (auto _ : st) {
      c = run_calibration(ctx, quick ? 16384 : 65536, 64);
      if (!(c.seconds > 0.0)) {
        st.SkipWithError("no GPU time for the calibration kernel");
        break;
      }
      st.SetIterationTime(c.seconds);
    }
    st.counters["samples"] = double(c.samples);
    st.counters["ns_per_sample"] = c.ns_per_sample;
    st.counters["gflops"] = c.gflops;
  })->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(iterations);

  // Column shading: each material specialization and method.
  const PlaneMaterial diffuse{1.0f, 0.0f, 0.0f}, glossy{0.2f, 1.0f, 0.0f}, aniso{0.3f, 1.0f, 0.8f};
  const std::pair<const char*, PlaneMaterial> materials[] = {{"diffuse", diffuse}, {"glossy", glossy}, {"anisotropic", aniso}};
  for (const auto& [mat_name, mat] : materials)
    for (Method m : {Method::Vsl, Method::Vpl, Method::VplClamped}) {
      ColumnCase c;
      c.material = mat;
      c.method = m;
      c.lights = quick ? 16 : 64;
      c.res = quick ? 64 : 128;
      c.name = std::string("columns/") + mat_name + "/" + method_label(m) + "/lights:" + std::to_string(c.lights) +
               "/res:" + std::to_string(c.res);
      add_column_case(ctx, cfg, c);
    }
  // The two forms of the column pass, on the standard case.
  for (ColumnsPass pass : {ColumnsPass::Compute, ColumnsPass::Raster}) {
    ColumnCase c;
    c.pass = pass;
    c.lights = quick ? 16 : 64;
    c.res = quick ? 64 : 128;
    c.material = glossy;
    c.name = std::string("columns/glossy/vsl/pass:") + (pass == ColumnsPass::Raster ? "raster" : "compute");
    add_column_case(ctx, cfg, c);
  }
  // Small cones take the cone-only branch; sample multipliers; lights per batch.
  for (float radius : quick ? std::vector<float>{0.01f} : std::vector<float>{0.01f, 0.1f, 1.0f}) {
    ColumnCase c;
    c.radius = radius;
    c.lights = quick ? 16 : 64;
    c.res = quick ? 64 : 128;
    c.name = "columns/glossy/vsl/radius:" + std::to_string(radius).substr(0, 4) + "/lights:" + std::to_string(c.lights);
    c.material = glossy;
    add_column_case(ctx, cfg, c);
  }
  for (int per_batch : quick ? std::vector<int>{4} : std::vector<int>{1, 4, 16, 64}) {
    ColumnCase c;
    c.lights = quick ? 16 : 64;
    c.res = quick ? 64 : 128;
    c.per_batch = per_batch;
    c.name = "columns/diffuse/vsl/lights_per_batch:" + std::to_string(per_batch);
    add_column_case(ctx, cfg, c);
  }
  // Scaling: cost against lights, pixels and samples (docs/bench.md).
  if (!quick) {
    for (int n : {8, 16, 32, 64, 128, 256, 512}) {
      ColumnCase c;
      c.lights = n;
      c.res = 96;
      c.name = "scaling/lights:" + std::to_string(n);
      add_column_case(ctx, cfg, c);
    }
    for (int r : {16, 32, 64, 128, 256, 512}) {
      ColumnCase c;
      c.lights = 32;
      c.res = r;
      c.name = "scaling/pixels:" + std::to_string(r * r);
      add_column_case(ctx, cfg, c);
    }
    for (float m : {1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 32.0f}) {
      ColumnCase c;
      c.lights = 32;
      c.res = 96;
      c.radius = 0.6f;
      c.multiplier = m;
      c.name = "scaling/samples:x" + std::to_string(int(m));
      add_column_case(ctx, cfg, c);
    }
  }
  // Shadow maps: resolution, batch size, triangles.
  if (quick) {
    add_shadow_case(ctx, cfg, 256, 16, 8);
  } else {
    for (int res : {128, 256, 512}) add_shadow_case(ctx, cfg, res, 16, 8);
    for (int batch : {1, 4, 16, 64}) add_shadow_case(ctx, cfg, 256, batch, 8);
    for (int cells : {1, 16, 64, 128}) add_shadow_case(ctx, cfg, 256, 16, cells);
  }
  for (RowsDevice d : {RowsDevice::Host, RowsDevice::Gpu}) {
    if (quick) {
      add_rows_case(ctx, cfg, d, 1000, 32);
    } else {
      for (int n : {1000, 10000}) add_rows_case(ctx, cfg, d, n, 100);
      add_rows_case(ctx, cfg, d, 10000, 300);
    }
  }
  // Scale: shadow-map cost against triangles (docs/bench.md, "Scale").
  if (quick) {
    add_scale_case(ctx, 20000, "simplified");
  } else {
    for (std::size_t n : {3112, 25000, 100000, 400000})
      for (const char* c : {"all", "culled", "simplified"}) add_scale_case(ctx, n, c);
  }
  add_host_cases(cfg);
}

}  // namespace vsl
