#include "render/progressive.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/running_mean.h"

namespace vsl {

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
  s.pass_first = s.pass_end = 0;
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
  const PixelRect rect = crop_rect(s);
  mean.reset(rect.width(), rect.height());
  const int first = s.pass_first, end = pass_range_end(s);
  if (first < 0 || first >= end || end > s.spp)
    fail("--passes ", first, ":", end, " is not a range of the ", s.spp, " passes");
  RenderResult out;
  // time_limit_fits: the next pass is predicted to take as long as the last,
  // the first less its setup.
  double last_pass = 0.0;
  for (int pass = first; pass < end; ++pass) {
    const double next = pass == first + 1 ? std::max(0.0, last_pass - s.first_pass_setup) : last_pass;
    if (pass > first && s.time_limit > 0.0 && elapsed() + (s.time_limit_fits ? next : 0.0) >= s.time_limit)
      break;
    if (pass > first && hooks.stop && hooks.stop->load()) break;
    const double pass_start = elapsed();
    RenderResult r = renderer.render(progressive_pass(one, pass));
    last_pass = elapsed() - pass_start;
    mean.add(r.image);
    out.stats.accumulate(r.stats);
    if (hooks.on_progress) hooks.on_progress(mean.count(), end - first);
    if (hooks.on_checkpoint && s.checkpoint > 0 && mean.count() % s.checkpoint == 0)
      hooks.on_checkpoint(mean.mean(), mean.count());
  }
  out.image = mean.mean();
  RenderStats::Progressive& p = out.stats.progressive;
  p.passes = mean.count();
  p.alpha = s.radius_alpha;
  p.last_radius_factor = progressive_radius_factor(first + p.passes - 1, s.radius_alpha);
  p.relative_error = mean.relative_error();
  p.seconds = elapsed();
  return out;
}

}  // namespace vsl
