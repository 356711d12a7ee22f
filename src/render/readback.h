// Copies an RGBA32F image (in GENERAL layout, last written by a compute
// shader) back to the host.
#pragma once

#include "core/image.h"
#include "gpu/context.h"
#include "gpu/resources.h"

namespace vsl {

Image read_back(Context& ctx, const Image2D& image);

}  // namespace vsl
