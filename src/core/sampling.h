// Pixel sampling shared by every renderer, so images compare pixel for pixel.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vsl {

// Offset in [0,1)^2 inside the pixel for sample `index` of `count`: the pixel
// centre when count == 1, otherwise the R2 low-discrepancy sequence (Roberts
// 2018) with a seed-dependent Cranley-Patterson rotation.
glm::vec2 pixel_jitter(std::uint32_t index, std::uint32_t count, std::uint64_t seed);

}  // namespace vsl
