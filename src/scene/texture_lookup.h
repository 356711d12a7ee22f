// Texture lookups on the CPU, matching the G-buffer's samplers: colour
// roles (base colour, emission) decoded from sRGB before filtering, as
// VK_FORMAT_R8G8B8A8_SRGB does, data roles (metallic-roughness, normals)
// linear; bilinear filtering; the texture's wrap modes; no mipmaps.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vsl {

// RGBA at glTF uv (u right, v down; (0,0) is the first texel's corner).
// `srgb`: RGB decoded from sRGB (alpha always linear). An empty texture
// reads as white.
glm::vec4 sample_texture(const Texture& tex, glm::vec2 uv, bool srgb = true);

// A material's texture at a surface point's UV sets: texture `ref` through
// its transform; white when the material has none.
glm::vec4 sample_ref(const Scene& scene, const TextureRef& ref, glm::vec2 uv0, glm::vec2 uv1, bool srgb);

// The material's base colour factor times its texture (if any) at TEXCOORD_0
// uv, without vertex colours (the renderers use evaluate_material).
glm::vec4 base_color_at(const Scene& scene, const Material& m, glm::vec2 uv);

}  // namespace vsl
