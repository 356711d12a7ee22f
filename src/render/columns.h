// Column shading: the chosen lights' shadow maps in batches, and their
// weighted contributions (shaders/columns.glsl, as a fragment or a compute
// pass) added to the image.
#pragma once

#include <vector>

#include "core/image.h"
#include "gpu/kernel.h"
#include "gpu/timer.h"
#include "host/mrcs.h"
#include "gpu/resources.h"
#include "render/gbuffer_pass.h"
#include "render/lights.h"
#include "render/scene_gpu.h"
#include "render/settings.h"
#include "shared/light.h"

namespace vsl {

// The shadow-map entry of a virtual light: a cube at p lifted off its own
// surface, or the orthographic map of a directional light. intensity.x
// holds `weight`, intensity.y the light's index in the full set.
GpuLight shadow_entry(const shader::VslLight& L, const Scene& scene, float weight, std::uint32_t index);

struct ColumnSet {
  std::vector<shader::VslLight> lights;
  std::vector<GpuLight> shadows;
};

// The columns stage: the representatives' shadow maps batch by batch, each
// batch shaded over the image (a compute pass or a full-screen fragment
// pass, RenderSettings::columns_pass) for each --spp sample; returns the
// image and fills the stats' counts and times.
Image shade_columns(Context& ctx, const Scene& scene, const SceneGpu& gpu_scene, GbufferPass& gbuffer,
                    const Image2D& accum, GpuTimer& timer,
                    const std::vector<shader::VslLight>& lights, const std::vector<Representative>& reps,
                    const RenderSettings& s, RenderStats& st);

// Builds the columns' pipelines for these settings into the Context's cache;
// render_lights runs it on another thread while the host evaluates the rows
// (lavapipe takes a quarter of a second over the shading shader).
void precompile_columns(Context& ctx, const Scene& scene, const RenderSettings& s);

}  // namespace vsl
