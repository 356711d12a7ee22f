// The path tracer's options from the render settings every command parses
// (--res, --spp, --seed, --indirect-only, --max-depth, --time-limit,
// --checkpoint), so
// render, view and the tests map them one way.
#pragma once

#include "host/path_tracer.h"
#include "render/settings.h"

namespace vsl {

inline PathTracerOptions path_tracer_options(const RenderSettings& s) {
  PathTracerOptions o;
  o.width = s.width;
  o.height = s.height;
  o.spp = s.spp;
  o.seed = s.seed;
  o.indirect_only = s.indirect_only;
  o.max_depth = s.max_depth;
  o.time_limit = s.time_limit;
  o.time_limit_fits = s.time_limit_fits;
  if (s.pixel_centres) o.pixel_positions = 1;
  o.checkpoint = s.checkpoint;
  const PixelRect r = crop_rect(s);
  o.x0 = r.x0, o.y0 = r.y0, o.x1 = r.x1, o.y1 = r.y1;
  o.pass_first = s.pass_first, o.pass_end = s.pass_end;
  return o;
}

}  // namespace vsl
