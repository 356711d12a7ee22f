// The headless frame: G-buffer, batched shadow maps and direct shading,
// accumulated over --spp jittered samples, read back as a linear image.
#pragma once

#include "core/image.h"
#include "gpu/context.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace vsl {

struct RenderResult {
  Image image;
  RenderStats stats;
};

RenderResult render_direct(Context& ctx, const Scene& scene, const RenderSettings& settings);

}  // namespace vsl
