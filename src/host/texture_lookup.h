// Base-colour texture lookups on the CPU, matching the G-buffer's sampler:
// VK_FORMAT_R8G8B8A8_SRGB (texels decoded to linear before filtering),
// bilinear filtering, repeat addressing, no mipmaps (maxLod 0).
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vsl {

// Linear RGBA at glTF uv (u right, v down; (0,0) is the first texel's
// corner). Alpha is stored linearly. An empty texture reads as white.
glm::vec4 sample_texture(const Texture& tex, glm::vec2 uv);

// The material's base colour factor times its texture at uv (if any).
glm::vec4 base_color_at(const Scene& scene, const Material& m, glm::vec2 uv);

}  // namespace vsl
