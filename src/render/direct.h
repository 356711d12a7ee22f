// The direct-light frame: the scene's lights and area samples, batched
// shadow maps and direct shading, accumulated over --spp jittered samples.
#pragma once

#include "gpu/context.h"
#include "gpu/resources.h"
#include "render/gbuffer_pass.h"
#include "render/renderer.h"
#include "render/scene_gpu.h"

namespace vsl {

// The scene's resources come from the Renderer (render/renderer.h).
RenderResult render_direct(Context& ctx, const Scene& scene, const RenderSettings& settings, SceneGpu& gpu_scene,
                           GbufferPass& gbuffer, Image2D& accum);

}  // namespace vsl
