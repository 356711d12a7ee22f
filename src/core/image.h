// Images: linear RGBA float pixels and their files. EXR keeps the radiance
// exactly (float32); PNG is an 8-bit sRGB view of it for eyes and diffs.
// Every writer goes through a temporary file that replaces the target only
// after a complete, closed write, so a failure never leaves a truncated file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vsl {

struct Image {  // linear RGBA float, row-major, top row first
  int width = 0;
  int height = 0;
  std::vector<float> rgba;  // width * height * 4

  Image() = default;
  Image(int w, int h);  // zero-filled

  float* at(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const float* at(int x, int y) const { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  std::size_t count_nonfinite() const;  // NaN/Inf values over R, G, B
  bool valid() const;  // non-empty, and rgba holds exactly width * height * 4 floats
};

// EXR string attributes, in the order written; read_exr returns them sorted by
// name (the order OpenEXR keeps its header in).
using Metadata = std::vector<std::pair<std::string, std::string>>;

// Where an image lies inside a larger one (--crop): an EXR's data window at
// (x, y) inside a full_width x full_height display window. Full size 0: the
// image is the whole of it.
struct ImageWindow {
  int x = 0, y = 0;
  int full_width = 0, full_height = 0;
};

// Float32 linear R, G, B (and A only if keep_alpha), ZIP-compressed, with the
// metadata as string attributes; a window makes the data window a part of
// the display window.
void write_exr(const std::string& path, const Image& img, const Metadata& meta = {},
               bool keep_alpha = false, const ImageWindow& window = {});
// Any half/float/uint R, G, B (and A) scanline or tiled file; missing A reads
// as 1. The pixels are the data window's; *window says where it lies.
Image read_exr(const std::string& path, Metadata* meta = nullptr, ImageWindow* window = nullptr);

// Radiance HDR (.hdr, RGBE) through stb_image: linear RGB, alpha 1. Throws
// vsl::Error "<path>: ..." when the file cannot be read or decoded.
Image read_hdr(const std::string& path);

// 8-bit sRGB RGB of the image scaled by 2^exposure_ev (alpha is dropped).
void write_png(const std::string& path, const Image& img, float exposure_ev = 0.0f);
// 8-bit RGB pixels as they are (e.g. a window capture), top row first.
void write_png_rgb8(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);
// IEC 61966-2-1 piecewise transfer, clamped to [0, 1], rounded; NaN -> 0.
std::uint8_t to_srgb8(float linear);

// Fails early (before a long render) with "cannot write '<path>': <reason>" if
// the directory is missing or not writable, or path is not a regular file.
void check_writable(const std::string& path);

}  // namespace vsl
