// Consistent progressive VSL (--method vsl-progressive): passes of plain VSL,
// each with its own light set, clustering and G-buffer jitter, whose k-NN
// radii shrink as progressive photon mapping's do (Hachisuka et al. 2008;
// Knaus and Zwicker 2011):
//   r_i^2 = r_{i-1}^2 (i + alpha) / (i + 1),  pass i = 1, 2, ...
// so r_i^2 ~ i^(alpha - 1): the bias of the running mean falls with the
// radius while each pass's variance grows more slowly than the mean averages
// it away, and the mean converges to the unbiased (VPL-limit) image.
// alpha = 1 keeps the radius: the mean of independent VSL renders.
#pragma once

#include "render/renderer.h"
#include "render/settings.h"

namespace vsl {

// r_pass / r_0 for pass 0, 1, 2, ... (1 at pass 0).
double progressive_radius_factor(int pass, double alpha);

// Pass `pass` of a progressive render as a plain render of `base.method`
// (vsl-progressive: vsl): seed and cluster seed + pass, radius scale times
// progressive_radius_factor, G-buffer samples number pass * spp + k of the
// jitter sequence (RenderSettings::jitter_pass). The one definition `vsl render`, the viewer
// and the tests use, so that a pass is reproducible on its own.
RenderSettings progressive_pass(const RenderSettings& base, int pass);

// --spp passes (or fewer: --time-limit, hooks.stop), their mean; stats sum
// the passes' stage times and record RenderStats::progressive.
RenderResult render_progressive(Renderer& renderer, const RenderSettings& s, const RenderHooks& hooks);

}  // namespace vsl
