// Radiance .hdr through stb_image, compiled here with static linkage (the
// glTF library carries its own copy).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_HDR
#include <stb_image.h>

#include <cstring>

#include "core/error.h"
#include "core/image.h"

namespace vsl {

Image read_hdr(const std::string& path) {
  int w = 0, h = 0, n = 0;
  float* data = stbi_loadf(path.c_str(), &w, &h, &n, 3);
  if (!data) fail(path, ": cannot read as Radiance HDR (", stbi_failure_reason() ? stbi_failure_reason() : "unknown", ")");
  Image img(w, h);
  for (std::size_t i = 0; i < std::size_t(w) * h; ++i) {
    std::memcpy(&img.rgba[4 * i], data + 3 * i, 3 * sizeof(float));
    img.rgba[4 * i + 3] = 1.0f;
  }
  stbi_image_free(data);
  return img;
}

}  // namespace vsl
