// Light from infinitely far away: a uniform sky (--sky) or an
// equirectangular radiance map (--env, .exr or .hdr), with the lookup,
// importance sampling by luminance and pdf that every estimator shares.
//
// Orientation (+Y up): direction d maps to u = 0.5 + atan2(d.x, -d.z) / (2 pi),
// v = acos(d.y) / pi, so the image's top row is straight up, its centre
// column looks down -Z (glTF's default view direction) and u = 0.75 looks
// along +X; `rotation` turns the map about +Y (counter-clockwise seen from
// above, as --env-rotate DEG). The map is piecewise constant per texel:
// radiance and pdf agree exactly.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace vsl {

class Environment {
 public:
  Environment() = default;
  static Environment uniform(glm::vec3 radiance);
  // Throws vsl::Error "<path>: ..." for a file that cannot be read, a
  // format other than .exr or .hdr, or radiance that is negative or not finite.
  static Environment from_file(const std::string& path, float rotation_radians);

  bool present() const { return present_; }
  bool is_uniform() const { return map_.empty(); }
  const std::string& source() const { return source_; }

  // Radiance arriving from unit direction d (travelling along -d).
  glm::vec3 radiance(glm::vec3 d) const;
  // A unit direction toward the sky with density pdf(d) over the sphere,
  // proportional to luminance x solid angle; u in [0,1)^2.
  glm::vec3 sample(glm::vec2 u, float& pdf) const;
  float pdf(glm::vec3 d) const;
  // The integral of radiance over the sphere (RGB, W / m^2 / sr * sr).
  glm::dvec3 integral() const { return integral_; }

 private:
  bool present_ = false;
  std::string source_;
  glm::vec3 uniform_{0.0f};
  int width_ = 0, height_ = 0;
  float rotation_ = 0.0f;
  std::vector<glm::vec3> map_;      // width * height, top row first
  std::vector<double> row_cdf_;     // height + 1, over rows (luminance x sin(theta))
  std::vector<double> col_cdf_;     // height * (width + 1), within each row
  std::vector<float> pixel_pdf_;    // per pixel: the probability of picking it
  glm::dvec3 integral_{0.0};

  void build();
  glm::vec2 to_uv(glm::vec3 d) const;
  glm::vec3 from_uv(glm::vec2 uv) const;
};

}  // namespace vsl
