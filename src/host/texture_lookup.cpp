#include "host/texture_lookup.h"

#include <array>
#include <cmath>

namespace vsl {

namespace {

// sRGB EOTF (IEC 61966-2-1) for the 256 8-bit codes.
const std::array<float, 256>& srgb_table() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[std::size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

glm::vec4 texel(const Texture& tex, int x, int y) {
  // Repeat addressing.
  x %= tex.width;
  y %= tex.height;
  if (x < 0) x += tex.width;
  if (y < 0) y += tex.height;
  const std::uint8_t* p = &tex.rgba8[(std::size_t(y) * std::size_t(tex.width) + std::size_t(x)) * 4];
  const auto& lut = srgb_table();
  return glm::vec4(lut[p[0]], lut[p[1]], lut[p[2]], p[3] / 255.0f);
}

}  // namespace

glm::vec4 sample_texture(const Texture& tex, glm::vec2 uv) {
  if (tex.width <= 0 || tex.height <= 0 ||
      tex.rgba8.size() < std::size_t(tex.width) * std::size_t(tex.height) * 4)
    return glm::vec4(1.0f);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return texel(tex, 0, 0);
  // Texel centres at (i + 0.5) / size, as Vulkan's linear filter.
  // Wrap first so that large uv keep their fraction.
  const float fu = uv.x - std::floor(uv.x);
  const float fv = uv.y - std::floor(uv.y);
  const float x = fu * float(tex.width) - 0.5f;
  const float y = fv * float(tex.height) - 0.5f;
  const float x0f = std::floor(x);
  const float y0f = std::floor(y);
  const float ax = x - x0f;
  const float ay = y - y0f;
  const int x0 = int(x0f);
  const int y0 = int(y0f);
  const glm::vec4 top = glm::mix(texel(tex, x0, y0), texel(tex, x0 + 1, y0), ax);
  const glm::vec4 bottom = glm::mix(texel(tex, x0, y0 + 1), texel(tex, x0 + 1, y0 + 1), ax);
  return glm::mix(top, bottom, ay);
}

glm::vec4 base_color_at(const Scene& scene, const Material& m, glm::vec2 uv) {
  if (m.base_color_texture < 0 || std::size_t(m.base_color_texture) >= scene.textures.size())
    return m.base_color;
  return m.base_color * sample_texture(scene.textures[std::size_t(m.base_color_texture)], uv);
}

}  // namespace vsl
