// Staging uploads into device-local buffers and images.
#pragma once

#include <cstddef>

#include "gpu/resources.h"

namespace vsl {

Buffer upload_buffer(Context& ctx, const void* data, std::size_t bytes, VkBufferUsageFlags usage);

// RGBA8 pixels into a sampled image, left in SHADER_READ_ONLY_OPTIMAL.
Image2D upload_rgba8(Context& ctx, const void* pixels, int width, int height, VkFormat format);

}  // namespace vsl
