// Copies an RGBA32F image (in GENERAL layout, last written by a compute
// shader) back to the host.
#pragma once

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/resources.h"

namespace vsl {

// area: the pixels to read (an empty extent: all).
Image read_back(Context& ctx, const Image2D& image, VkRect2D area = {});

}  // namespace vsl
