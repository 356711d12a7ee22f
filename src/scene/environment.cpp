#include "scene/environment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/image.h"

namespace vsl {

namespace {

constexpr double kPi = 3.14159265358979323846;

double luminance(const glm::vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

Environment Environment::uniform(glm::vec3 radiance) {
  Environment e;
  e.present_ = true;
  e.uniform_ = radiance;
  e.source_ = "uniform sky";
  e.integral_ = glm::dvec3(radiance) * (4.0 * kPi);
  return e;
}

Environment Environment::from_file(const std::string& path, float rotation) {
  const std::string ext = lower_extension(path);
  Image img;
  if (ext == ".exr") {
    img = read_exr(path);
  } else if (ext == ".hdr") {
    img = read_hdr(path);
  } else {
    fail(path, ": an environment map must be an equirectangular .exr or .hdr file");
  }
  if (img.width < 1 || img.height < 1) fail(path, ": the environment map is empty");
  Environment e;
  e.present_ = true;
  e.source_ = path;
  e.width_ = img.width;
  e.height_ = img.height;
  e.rotation_ = rotation;
  e.map_.resize(std::size_t(img.width) * img.height);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.at(x, y);
      const glm::vec3 c(p[0], p[1], p[2]);
      if (!std::isfinite(c.x + c.y + c.z) || c.x < 0.0f || c.y < 0.0f || c.z < 0.0f)
        fail(path, ": pixel (", x, ", ", y, ") holds radiance (", c.x, ", ", c.y, ", ", c.z,
             "), not finite and non-negative");
      e.map_[std::size_t(y) * img.width + x] = c;
    }
  e.build();
  return e;
}

// Each texel is picked with probability proportional to its luminance
// times the solid angle it covers, (2 pi / W)(cos theta0 - cos theta1).
void Environment::build() {
  const int W = width_, H = height_;
  row_cdf_.assign(std::size_t(H) + 1, 0.0);
  col_cdf_.assign(std::size_t(H) * (W + 1), 0.0);
  pixel_pdf_.assign(std::size_t(W) * H, 0.0f);
  integral_ = glm::dvec3(0.0);
  std::vector<double> weight(std::size_t(W) * H);
  for (int y = 0; y < H; ++y) {
    const double solid = 2.0 * kPi / W * (std::cos(kPi * y / H) - std::cos(kPi * (y + 1) / H));
    double row = 0.0;
    for (int x = 0; x < W; ++x) {
      const glm::vec3 c = map_[std::size_t(y) * W + x];
      integral_ += glm::dvec3(c) * solid;
      const double w = luminance(c) * solid;
      weight[std::size_t(y) * W + x] = w;
      row += w;
      col_cdf_[std::size_t(y) * (W + 1) + x + 1] = row;
    }
    for (int x = 0; x <= W; ++x) col_cdf_[std::size_t(y) * (W + 1) + x] /= row > 0.0 ? row : 1.0;
    row_cdf_[std::size_t(y) + 1] = row_cdf_[std::size_t(y)] + row;
  }
  const double total = row_cdf_.back();
  if (!(total > 0.0)) return;  // black: nothing to sample (pdf 0 everywhere)
  for (double& c : row_cdf_) c /= total;
  for (std::size_t i = 0; i < weight.size(); ++i) pixel_pdf_[i] = float(weight[i] / total);
}

glm::vec2 Environment::to_uv(glm::vec3 d) const {
  const float phi = std::atan2(d.x, -d.z) - rotation_;
  float u = 0.5f + phi * float(0.5 / kPi);
  u -= std::floor(u);
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) * float(1.0 / kPi);
  return {u, v};
}

glm::vec3 Environment::from_uv(glm::vec2 uv) const {
  const double phi = (uv.x - 0.5) * 2.0 * kPi + rotation_;
  const double theta = uv.y * kPi;
  const double s = std::sin(theta);
  return glm::vec3(float(s * std::sin(phi)), float(std::cos(theta)), float(-s * std::cos(phi)));
}

glm::vec3 Environment::radiance(glm::vec3 d) const {
  if (!present_) return glm::vec3(0.0f);
  if (map_.empty()) return uniform_;
  const glm::vec2 uv = to_uv(d);
  const int x = std::min(int(uv.x * width_), width_ - 1);
  const int y = std::min(int(uv.y * height_), height_ - 1);
  return map_[std::size_t(y) * width_ + x];
}

glm::vec3 Environment::sample(glm::vec2 u, float& pdf_out) const {
  pdf_out = 0.0f;
  if (!present_) return glm::vec3(0.0f, 1.0f, 0.0f);
  if (map_.empty()) {  // uniform over the sphere
    const float z = 1.0f - 2.0f * u.x;
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const float phi = float(2.0 * kPi) * u.y;
    pdf_out = float(0.25 / kPi);
    return glm::vec3(r * std::cos(phi), z, r * std::sin(phi));
  }
  if (!(row_cdf_.back() > 0.0)) return glm::vec3(0.0f, 1.0f, 0.0f);
  // A row by the marginal, a texel by the row's conditional, reusing each
  // uniform's remainder for the position inside the texel.
  const auto ry = std::upper_bound(row_cdf_.begin(), row_cdf_.end(), double(u.y));
  const int y = std::clamp(int(ry - row_cdf_.begin()) - 1, 0, height_ - 1);
  const double y0 = row_cdf_[std::size_t(y)], y1 = row_cdf_[std::size_t(y) + 1];
  const double fy = y1 > y0 ? (u.y - y0) / (y1 - y0) : 0.5;
  const auto row = col_cdf_.begin() + std::ptrdiff_t(std::size_t(y) * (width_ + 1));
  const auto rx = std::upper_bound(row, row + width_ + 1, double(u.x));
  const int x = std::clamp(int(rx - row) - 1, 0, width_ - 1);
  const double x0 = row[x], x1 = row[x + 1];
  const double fx = x1 > x0 ? (u.x - x0) / (x1 - x0) : 0.5;
  // Kept off the texel's edges, so a sample is never exactly at a pole
  // (where the density over directions has no finite value).
  const glm::vec2 uv(float((x + std::clamp(fx, 1e-6, 1.0 - 1e-6)) / width_),
                     float((y + std::clamp(fy, 1e-6, 1.0 - 1e-6)) / height_));
  // The density from the texel and uv themselves: recomputed from the
  // direction, a point within float rounding of a pole reads sin(theta) = 0.
  const double st = std::sin(double(uv.y) * kPi);
  pdf_out = float(double(pixel_pdf_[std::size_t(y) * width_ + x]) * width_ * height_ / (2.0 * kPi * kPi * st));
  return from_uv(uv);
}

float Environment::pdf(glm::vec3 d) const {
  if (!present_) return 0.0f;
  if (map_.empty()) return float(0.25 / kPi);
  const glm::vec2 uv = to_uv(d);
  const int x = std::min(int(uv.x * width_), width_ - 1);
  const int y = std::min(int(uv.y * height_), height_ - 1);
  const double s = std::sin(double(uv.y) * kPi);
  if (!(s > 1e-12)) return 0.0f;
  return float(double(pixel_pdf_[std::size_t(y) * width_ + x]) * width_ * height_ / (2.0 * kPi * kPi * s));
}

}  // namespace vsl
