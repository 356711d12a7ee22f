// The frame loop both renderers share: the accumulation image is cleared;
// then for each light batch its shadow maps are drawn, and for each of the
// --spp jittered samples the G-buffer is rasterized (once in all at --spp 1)
// and a shading dispatch adds the batch's light (weighted 1/spp) into the
// image.
#pragma once

#include <functional>
#include <vector>

#include "core/image.h"
#include "gpu/timer.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/settings.h"
#include "render/shadow_pass.h"
#include "shared/types.h"

namespace vsl {

struct AccumulateDesc {
  const char* progress_label = "render: batch";
  const char* shade_stage = "shading";  // the stats key of the shading time
  uint32_t shadow_resolution = 0;
  bool add_emission = true;  // emitters seen by the camera, added once
  // Records one shading dispatch over `area` (the --crop window); `push` is
  // filled in for the batch and sample, its origin at the area's corner.
  // new_gbuffer: the G-buffer was drawn since the last call (always the
  // first; with --spp 1 only the first), so what is derived from it is stale.
  std::function<void(VkCommandBuffer, const shader::ShadePush&, const VkRect2D& area, bool new_gbuffer)> shade;
};

// The --crop window as a render area.
VkRect2D render_area(const RenderSettings& s);

// Renders into `accum` (RGBA32F storage image) and reads back the --crop
// window of it.
Image accumulate(Context& ctx, const Scene& scene, const RenderSettings& s, GbufferPass& gbuffer, ShadowPass& shadow,
                 std::vector<LightBatch> batches, const Image2D& accum, GpuTimer& timer, RenderStats& stats,
                 const AccumulateDesc& desc);

}  // namespace vsl
