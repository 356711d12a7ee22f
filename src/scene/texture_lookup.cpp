#include "scene/texture_lookup.h"

#include <algorithm>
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

// One coordinate under a wrap mode (Vulkan's REPEAT, CLAMP_TO_EDGE,
// MIRRORED_REPEAT on texel indices).
int address(int i, int n, Wrap w) {
  switch (w) {
    case Wrap::Clamp: return i < 0 ? 0 : (i >= n ? n - 1 : i);
    case Wrap::Mirror: {
      int m = i % (2 * n);
      if (m < 0) m += 2 * n;
      return m < n ? m : 2 * n - 1 - m;
    }
    case Wrap::Repeat: break;
  }
  int m = i % n;
  return m < 0 ? m + n : m;
}

glm::vec4 texel(const Texture& tex, int x, int y, bool srgb) {
  x = address(x, tex.width, tex.wrap_s);
  y = address(y, tex.height, tex.wrap_t);
  const std::uint8_t* p = &tex.rgba8[(std::size_t(y) * std::size_t(tex.width) + std::size_t(x)) * 4];
  if (!srgb) return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
  const auto& lut = srgb_table();
  return glm::vec4(lut[p[0]], lut[p[1]], lut[p[2]], p[3] / 255.0f);
}

}  // namespace

glm::vec4 sample_texture(const Texture& tex, glm::vec2 uv, bool srgb) {
  if (tex.width <= 0 || tex.height <= 0 ||
      tex.rgba8.size() < std::size_t(tex.width) * std::size_t(tex.height) * 4)
    return glm::vec4(1.0f);
  if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return texel(tex, 0, 0, srgb);
  // Texel centres at (i + 0.5) / size, as Vulkan's linear filter. Repeating
  // textures wrap first so that large uv keep their fraction.
  const float fu = tex.wrap_s == Wrap::Repeat ? uv.x - std::floor(uv.x) : uv.x;
  const float fv = tex.wrap_t == Wrap::Repeat ? uv.y - std::floor(uv.y) : uv.y;
  const float x = std::clamp(fu, -1e6f, 1e6f) * float(tex.width) - 0.5f;
  const float y = std::clamp(fv, -1e6f, 1e6f) * float(tex.height) - 0.5f;
  const float x0f = std::floor(x);
  const float y0f = std::floor(y);
  const float ax = x - x0f;
  const float ay = y - y0f;
  const int x0 = int(x0f);
  const int y0 = int(y0f);
  const glm::vec4 top = glm::mix(texel(tex, x0, y0, srgb), texel(tex, x0 + 1, y0, srgb), ax);
  const glm::vec4 bottom = glm::mix(texel(tex, x0, y0 + 1, srgb), texel(tex, x0 + 1, y0 + 1, srgb), ax);
  return glm::mix(top, bottom, ay);
}

glm::vec4 sample_ref(const Scene& scene, const TextureRef& ref, glm::vec2 uv0, glm::vec2 uv1, bool srgb) {
  if (!ref.present() || std::size_t(ref.texture) >= scene.textures.size()) return glm::vec4(1.0f);
  return sample_texture(scene.textures[std::size_t(ref.texture)], ref.map(ref.texcoord == 1 ? uv1 : uv0), srgb);
}

glm::vec4 base_color_at(const Scene& scene, const Material& m, glm::vec2 uv) {
  return m.base_color * sample_ref(scene, m.base_color_texture, uv, uv, true);
}

}  // namespace vsl
