// Small pieces every pass of the frame shares: barriers, the G-buffer's
// bindings, the shadow array's layer budget, the many-light constants.
#pragma once

#include <vector>

#include "gpu/kernel.h"
#include "gpu/pipeline.h"
#include "render/gbuffer_pass.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace vsl {

void memory_barrier(VkCommandBuffer cb, VkPipelineStageFlags src, VkAccessFlags src_access, VkPipelineStageFlags dst,
                    VkAccessFlags dst_access);

// The G-buffer images and the material table, as gbuffer_read.glsl binds them.
std::vector<Kernel::Binding> gbuffer_bindings();
void write_gbuffer(DescriptorWriter& w, const GbufferPass& g, VkBuffer materials);

// Array layers one shadow batch may use: the memory budget over the layer
// size, within the device's layer limits, and at least one cube.
uint32_t max_shadow_layers(const Context& ctx, int resolution, std::size_t budget);

// HAS_ANISOTROPY, METHOD and VSL_CREASE, in the shaders' constant ids.
Specialization many_light_specialization(const Scene& scene, const RenderSettings& s);

}  // namespace vsl
