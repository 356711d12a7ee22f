#include "render/progressive.h"

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/running_mean.h"

namespace vsl {

namespace {

void add_seconds(std::vector<std::pair<std::string, double>>& to, const std::vector<std::pair<std::string, double>>& from) {
  for (const auto& [name, t] : from) {
    bool found = false;
    for (auto& [n, sum] : to)
      if (n == name) sum += t, found = true;
    if (!found) to.emplace_back(name, t);
  }
}

}  // namespace

double progressive_radius_factor(int pass, double alpha) {
  double r2 = 1.0;
  for (int i = 1; i <= pass; ++i) r2 *= (double(i) + alpha) / (double(i) + 1.0);
  return std::sqrt(r2);
}

RenderSettings progressive_pass(const RenderSettings& base, int pass) {
  RenderSettings s = base;
  if (s.method == Method::VslProgressive) s.method = Method::Vsl;
  s.seed = base.seed + std::uint64_t(pass);
  s.cluster_seed = base.cluster_seed + std::uint64_t(pass);
  s.radius_scale = float(double(base.radius_scale) * progressive_radius_factor(pass, base.radius_alpha));
  s.jitter_pass = pass;
  s.time_limit = 0.0, s.checkpoint = 0;
  return s;
}

RenderResult render_progressive(Renderer& renderer, const RenderSettings& s, const RenderHooks& hooks) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // One G-buffer sample per pass: --spp counts the passes (pbrt-v4's SPPM).
  RenderSettings one = s;
  one.spp = 1;
  one.quiet = true;  // the passes' own stage progress: the caller shows the passes
  RunningMean mean;
  mean.reset(s.width, s.height);
  RenderResult out;
  // time_limit_fits: the next pass is predicted to take as long as the last
  // (the first also compiles pipelines).
  double last_pass = 0.0;
  for (int pass = 0; pass < s.spp; ++pass) {
    if (pass > 0 && s.time_limit > 0.0 && elapsed() + (s.time_limit_fits ? last_pass : 0.0) >= s.time_limit) break;
    if (pass > 0 && hooks.stop && hooks.stop->load()) break;
    const double pass_start = elapsed();
    RenderResult r = renderer.render(progressive_pass(one, pass));
    last_pass = elapsed() - pass_start;
    mean.add(r.image);
    add_seconds(out.stats.stage_seconds, r.stats.stage_seconds);
    add_seconds(out.stats.host_seconds, r.stats.host_seconds);
    out.stats.lights = r.stats.lights;
    out.stats.shadow_maps += r.stats.shadow_maps;
    out.stats.shadow_triangles += r.stats.shadow_triangles;
    out.stats.batches += r.stats.batches;
    out.stats.virtual_lights += r.stats.virtual_lights;
    out.stats.rows += r.stats.rows;
    out.stats.columns += r.stats.columns;
    for (const auto& c : r.stats.nonfinite) out.stats.nonfinite.push_back(c);
    if (hooks.on_progress) hooks.on_progress(mean.count(), s.spp);
    if (hooks.on_checkpoint && s.checkpoint > 0 && mean.count() % s.checkpoint == 0)
      hooks.on_checkpoint(mean.mean(), mean.count());
  }
  out.image = mean.mean();
  RenderStats::Progressive& p = out.stats.progressive;
  p.passes = mean.count();
  p.alpha = s.radius_alpha;
  p.last_radius_factor = progressive_radius_factor(p.passes - 1, s.radius_alpha);
  p.relative_error = mean.relative_error();
  p.seconds = elapsed();
  return out;
}

}  // namespace vsl
