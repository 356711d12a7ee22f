// PNG through stb_image_write, compiled here with static linkage: the
// libtinygltf shared library carries its own stb symbols.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"  // static: unused parts warn
#include <stb_image_write.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"

namespace vsl {

std::uint8_t to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also NaN
  if (linear >= 1.0f) return 255;
  // Double precision keeps the rounding faithful to the analytic curve.
  const double x = linear;
  const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
  return std::uint8_t(std::lround(std::min(1.0, s) * 255.0));
}

void write_png(const std::string& path, const Image& img, float exposure_ev) {
  if (!img.valid())
    vsl::fail(path, ": cannot write: ", img.width, "x", img.height, " image holds ",
              img.rgba.size(), " floats");
  if (!std::isfinite(exposure_ev)) vsl::fail(path, ": cannot write: exposure is not finite");
  const float scale = std::exp2(exposure_ev);
  std::vector<std::uint8_t> rgb(std::size_t(img.width) * img.height * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = to_srgb8(img.rgba[4 * i + c] * scale);
  write_png_rgb8(path, img.width, img.height, rgb);
}

void write_png_rgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * height * 3)
    vsl::fail(path, ": cannot write: ", width, "x", height, " image holds ", rgb.size(), " bytes");
  AtomicFile file(path);
  // stb calls back with C frames on the stack: record failures, don't throw.
  auto sink = [](void* ctx, void* data, int size) {
    static_cast<AtomicFile*>(ctx)->write(data, std::size_t(size));
  };
  if (!stbi_write_png_to_func(sink, &file, width, height, 3, rgb.data(), width * 3))
    file.abandon("PNG encoding failed");
  file.commit();
}

}  // namespace vsl
