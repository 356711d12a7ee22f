// MRCS rows (docs/method.md section 5): the reduced matrix, one value per (row,
// light), the light's contribution at a sampled pixel's surface point times
// its visibility. Two implementations of one definition:
//  - host: Embree shadow rays, exact visibility, the shared C++ integral
//    (shared/contribution.h) on every core;
//  - gpu: a cube shadow map at each row point, every light looked up in it.
// docs/bench.md compares them; RenderSettings::rows_on picks one.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "host/mrcs.h"
#include "host/ray_scene.h"
#include "render/settings.h"
#include "scene/scene.h"
#include "shared/light.h"

namespace vsl {

// One random pixel in each of about `rows` blocks tiling the image.
std::vector<glm::uvec2> row_pixels(int rows, int width, int height, std::uint64_t seed);

// The rows on the host. A row's point is where the camera ray through its
// pixel (at the G-buffer's first jitter) first hits; a ray that hits
// nothing gives a row of zeros. The sample streams are the columns' own
// (light_stream of the pixel's index, the light's index and the seed).
ReducedMatrix rows_on_host(const Scene& scene, const RayScene& rays, const std::vector<shader::VslLight>& lights,
                           const std::vector<glm::uvec2>& pixels, const RenderSettings& settings);

class Context;
class GbufferPass;
class GpuTimer;
class SceneGpu;
struct RenderStats;

// The rows on the GPU: rasterizes the G-buffer (the first jitter), a cube
// map at each row point, and every light in `light_buffer` (VslLight
// records, `light_count` of them) looked up in it, batch by batch.
ReducedMatrix rows_on_gpu(Context& ctx, const Scene& scene, const SceneGpu& gpu_scene, GbufferPass& gbuffer,
                          GpuTimer& timer, VkBuffer light_buffer, std::uint32_t light_count,
                          const std::vector<glm::uvec2>& pixels, const RenderSettings& settings, RenderStats& stats);

}  // namespace vsl
