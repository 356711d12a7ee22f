#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <optional>
#include <thread>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/image.h"
#include "core/error.h"
#include "core/progress.h"
#include "gpu/context.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/budget.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "scene/builtin.h"
#include "scene/camera.h"
#include "vsl_version.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string joined_args(const Options& o) {
  std::string s;
  for (std::size_t i = 0; i < o.args.size(); ++i) s += (i ? " " : "") + o.args[i];
  return s;
}

// What parts of one image must share (vsl merge): the settings, the camera
// and the environment; not the crop or the pass range.
std::string part_key(const Options& o, const RenderSettings& rs, const Scene& scene) {
  std::ostringstream k;
  k.precision(9);
  const Camera c = active_camera(scene);
  k << settings_key(rs) << " camera " << c.position.x << "," << c.position.y << "," << c.position.z << " "
    << c.forward.x << "," << c.forward.y << "," << c.forward.z << " " << c.up.x << "," << c.up.y << "," << c.up.z
    << " " << c.yfov << " env '" << o.env << "' " << o.env_rotate_degrees << " sky ";
  if (o.sky) k << (*o.sky)[0] << "," << (*o.sky)[1] << "," << (*o.sky)[2];
  k << " subdivide " << o.subdivide;
  return k.str();
}

// An EXR of the render's --crop window, placed in the whole image.
ImageWindow part_window(const RenderSettings& rs) {
  const PixelRect r = crop_rect(rs);
  return cropped(rs) ? ImageWindow{r.x0, r.y0, rs.width, rs.height} : ImageWindow{};
}

// Ctrl-C during a progressive render (pt, vsl-progressive): finish the
// pass, write what is done.
std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int) { g_interrupted.store(true); }

RenderResult run_progressive(const Options& o, const RenderSettings& rs, Renderer& renderer, const Metadata& meta,
                             Clock::time_point start) {
  RenderHooks hooks;
  hooks.stop = &g_interrupted;
  // A budget's passes are open-ended: its progress is in seconds of it.
  const bool budget = o.budget > 0.0;
  Progress progress(budget ? "render: seconds of the budget" : "render: pass",
                    budget ? int(std::ceil(o.budget)) : rs.spp, rs.quiet);
  hooks.on_progress = [&](int passes, int) {
    progress.update(budget ? std::min(int(seconds_since(start)), int(std::ceil(o.budget))) : passes);
  };
  hooks.on_checkpoint = [&](const Image& img, int passes) {
    Metadata m = meta;
    m.push_back({"vsl:passes", std::to_string(passes)});
    write_exr(o.exr, img, m, false, part_window(rs));
    write_png(o.png, img, o.exposure);
  };
  RenderResult r = renderer.render(rs, hooks);
  std::signal(SIGINT, SIG_DFL);
  progress.finish();
  const int passes = rs.method == Method::Pt ? r.stats.path_tracer.passes : r.stats.progressive.passes;
  if (g_interrupted.load() && !rs.quiet)
    std::fprintf(stderr, "vsl: interrupted after %d passes; writing them\n", passes);
  if (passes == 0) fail("interrupted before the first pass finished: nothing to write");
  return r;
}

}  // namespace

int validation_status(int messages) {
  if (messages == 0) return 0;
  std::fprintf(stderr, "vsl: %d validation message(s): failing\n", messages);
  return 3;
}

int cmd_render(const Options& o) {
  const auto t0 = Clock::now();
  // Installed first, so an early Ctrl-C is not lost either.
  const bool budget = o.budget > 0.0;
  if (budget || is_progressive(o.render.method)) std::signal(SIGINT, on_interrupt);
  // Refuse unwritable outputs before any work is done.
  check_writable(o.exr);
  check_writable(o.png);
  if (!o.stats.empty()) check_writable(o.stats);

  Scene scene = load_for_command(o);
  const double t_load = seconds_since(t0);

  std::optional<Context> ctx;
  if (budget || o.render.method != Method::Pt) ctx.emplace(context_options(o));
  Renderer renderer(ctx ? &*ctx : nullptr, scene);
  // --budget: plan, then run the choice (its time limit is what is left).
  RenderSettings rs = o.render;
  std::optional<BudgetPlan> plan;
  if (budget) {
    // Writing the outputs comes after the last pass: kept out of the budget.
    const double margin = 0.02 * o.budget + 2e-7 * double(rs.width) * rs.height;
    const double left = o.budget - seconds_since(t0) - margin;
    if (left <= 0.0)
      fail("--budget ", o.budget, ": loading the scene and starting the device took ",
           std::round(seconds_since(t0) * 100.0) / 100.0, " s of it; give more time");
    plan = plan_budget(renderer, &*ctx, scene, o.render, left);
    rs = plan->settings;
    if (!rs.quiet) std::fprintf(stderr, "vsl: %s\n", describe(*plan).c_str());
  }
  const bool progressive = is_progressive(rs.method);
  const bool cpu = rs.method == Method::Pt;
  const std::string device = cpu ? cat("CPU (Embree, ", std::thread::hardware_concurrency(), " threads)")
                                 : ctx->device_name();
  if (!rs.quiet)
    std::fprintf(stderr, "vsl: %s: %zu triangles, %zu punctual lights, method %s on %s\n", o.scene.c_str(),
                 scene.triangle_count(), scene.lights.size(), method_name(rs.method), device.c_str());

  Metadata meta = {{"vsl:scene", o.scene},
                   {"vsl:command", joined_args(o)},
                   {"vsl:device", device},
                   {"vsl:gitRevision", VSL_GIT_REVISION},
                   {"vsl:settings", part_key(o, rs, scene)}};
  if (progressive) {
    meta.push_back({"vsl:spp", std::to_string(rs.spp)});
    meta.push_back({"vsl:passFirst", std::to_string(rs.pass_first)});
  }
  const auto t1 = Clock::now();
  RenderResult r;
  if (progressive) {
    r = run_progressive(o, rs, renderer, meta, t0);
    if (rs.check && cpu) r.stats.nonfinite.emplace_back("path_trace", r.image.count_nonfinite());
  } else {
    r = renderer.render(rs);
  }
  const RenderStats::PathTracer& pt = r.stats.path_tracer;
  const double t_render = seconds_since(t1);
  meta.push_back({"vsl:renderSeconds", std::to_string(t_render)});
  if (progressive)
    meta.push_back({"vsl:passes", std::to_string(cpu ? pt.passes : r.stats.progressive.passes)});

  const std::size_t nonfinite = r.image.count_nonfinite();
  if (nonfinite) std::fprintf(stderr, "vsl: warning: %zu non-finite pixel values\n", nonfinite);

  write_exr(o.exr, r.image, meta, false, part_window(rs));
  write_png(o.png, r.image, o.exposure);

  if (!o.stats.empty()) {
    nlohmann::json j;
    j["scene"] = o.scene;
    j["device"] = device;
    j["git_revision"] = VSL_GIT_REVISION;
    j["resolution"] = {{"width", o.render.width}, {"height", o.render.height}};
    const PixelRect cr = crop_rect(rs);
    j["crop"] = {{"x0", cr.x0}, {"y0", cr.y0}, {"x1", cr.x1}, {"y1", cr.y1}};
    if (progressive) j["pass_range"] = {rs.pass_first, pass_range_end(rs)};
    j["settings"] = {{"method", method_name(rs.method)},
                     {"spp", rs.spp},
                     {"seed", rs.seed},
                     {"lights", rs.lights},
                     {"rows", rs.rows},
                     {"cols", rs.cols},
                     {"radius_k", rs.radius_k},
                     {"radius_scale", rs.radius_scale},
                     {"radius_alpha", rs.radius_alpha},
                     {"vsl_samples", rs.vsl_samples},
                     {"vsl_crease", rs.vsl_crease},
                     {"max_depth", rs.max_depth},
                     {"clamp", rs.clamp},
                     {"indirect_only", rs.indirect_only},
                     {"area_samples", rs.area_samples},
                     {"shadow_resolution", rs.method == Method::Direct ? rs.shadow_resolution : rs.light_shadow_resolution},
                     {"exposure", o.exposure}};
    j["counts"] = {{"triangles", scene.triangle_count()},
                   {"punctual_lights", scene.lights.size()},
                   {"emissive_triangles", emissive_triangles(scene).size()},
                   {"shadowed_lights", r.stats.lights},
                   {"shadow_maps", r.stats.shadow_maps},
                   {"shadow_triangles", r.stats.shadow_triangles},
                   {"tile_light_pairs", r.stats.tile_light_pairs},
                   {"tile_light_pairs_kept", r.stats.tile_light_pairs_kept},
                   {"tile_light_pairs_cone_only", r.stats.tile_light_pairs_cone_only},
                   {"batches", r.stats.batches},
                   {"virtual_lights", r.stats.virtual_lights},
                   {"rows", r.stats.rows},
                   {"columns", r.stats.columns}};
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [name, t] : r.stats.stage_seconds) stages[name] = t;
    j["gpu_seconds"] = stages;
    nlohmann::json host = nlohmann::json::object();
    for (const auto& [name, t] : r.stats.host_seconds) host[name] = t;
    j["host_seconds"] = host;
    j["seconds"] = {{"load", t_load}, {"render", t_render}, {"total", seconds_since(t0)}};
    j["nonfinite_values"] = nonfinite;
    if (o.render.check) {
      nlohmann::json c = nlohmann::json::object();
      for (const auto& [stage, n] : r.stats.nonfinite) c[stage] = n;
      j["check"] = c;
    }
    if (r.stats.rows > 0)
      j["mrcs"] = {{"empty_columns", r.stats.mrcs_empty_columns},
                   {"largest_weight", r.stats.mrcs_largest_weight},
                   {"largest_weight_cluster", r.stats.mrcs_largest_weight_cluster},
                   {"max_weight_over_size", r.stats.mrcs_max_weight_over_size}};
    j["validation_messages"] = ctx ? ctx->validation_messages() : 0;
    if (cpu)
      j["path_tracer"] = {{"passes", pt.passes},
                          {"paths", pt.paths},
                          {"paths_per_second", pt.seconds > 0.0 ? double(pt.paths) / pt.seconds : 0.0},
                          {"rays", pt.rays},
                          {"rays_per_second", pt.seconds > 0.0 ? double(pt.rays) / pt.seconds : 0.0},
                          {"threads", pt.threads},
                          {"interrupted", g_interrupted.load()}};
    if (plan) {
      nlohmann::json cands = nlohmann::json::array();
      for (const BudgetCandidate& c : plan->candidates)
        cands.push_back({{"name", c.name},
                         {"pass_seconds", c.pass_seconds},
                         {"first_pass_setup", c.first_pass_setup},
                         {"pass_margin", c.pass_margin},
                         {"single_margin", c.single_margin},
                         {"passes", c.passes},
                         {"relmse", std::isfinite(c.relmse) ? nlohmann::json(c.relmse) : nlohmann::json(nullptr)}});
      j["budget"] = {{"seconds", o.budget},
                     {"chosen", plan->candidates[std::size_t(plan->chosen)].name},
                     {"method", method_name(rs.method)},
                     {"candidates", cands},
                     {"planning_seconds", plan->pilot_seconds},
                     {"planning", {{"calibrations", plan->calibration_seconds},
                                   {"pt_pilot", plan->pt_pilot_seconds},
                                   {"vsl_probe", plan->probe_seconds},
                                   {"vsl_pilot", plan->vsl_pilot_seconds}}},
                     {"pt_pass_variance", plan->pt_pass_variance},
                     {"vsl_pilot_passes", plan->vsl_pilot_passes},
                     {"vsl_pass_variance", plan->vsl_pass_variance},
                     {"gpu_calibration_ns", plan->gpu_calibration_ns},
                     {"row_light_seconds", plan->row_light_seconds},
                     {"cpu_calibration_ns", plan->cpu_calibration_ns}};
    }
    if (rs.method == Method::VslProgressive) {
      const RenderStats::Progressive& p = r.stats.progressive;
      j["progressive"] = {{"passes", p.passes},
                          {"alpha", p.alpha},
                          {"last_radius_factor", p.last_radius_factor},
                          {"relative_error", p.relative_error},
                          {"seconds", p.seconds},
                          {"interrupted", g_interrupted.load()}};
    }
    write_text_file(o.stats, j.dump(2) + "\n");
  }
  if (!o.render.quiet)
    std::fprintf(stderr, "vsl: wrote %s and %s (%dx%d, %.2f s)\n", o.exr.c_str(), o.png.c_str(),
                 o.render.width, o.render.height, seconds_since(t0));
  // --check: the first stage with a NaN or Inf is where it came from.
  std::size_t bad = 0;
  for (const auto& [stage, n] : r.stats.nonfinite)
    if (n) {
      std::fprintf(stderr, "vsl: check: %zu non-finite values after stage '%s'\n", n, stage.c_str());
      bad += n;
    }
  const int status = ctx ? validation_status(ctx->validation_messages()) : 0;
  if (status) return status;
  return bad ? 5 : 0;
}

int cmd_devices(const Options&) {
  const auto devs = Context::list_devices();
  if (devs.empty()) {
    std::printf("no Vulkan devices\n");
    return 1;
  }
  for (std::size_t i = 0; i < devs.size(); ++i)
    std::printf("%zu: %s (Vulkan %u.%u)\n", i, devs[i].name.c_str(), VK_API_VERSION_MAJOR(devs[i].api_version),
                VK_API_VERSION_MINOR(devs[i].api_version));
  return 0;
}

}  // namespace vsl
