// Irradiance from a uniformly emitting polygon, in closed form (Lambert's
// formula): E = L / 2 * sum_i angle(v_i, v_i+1) * n . unit(v_i x v_i+1),
// with v_i the unit directions from the point to the vertices. Exact when the
// whole polygon lies above the receiver's horizon and faces it.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace vsl::test {

inline double polygon_irradiance(const glm::dvec3& x, const glm::dvec3& n, const std::vector<glm::dvec3>& verts,
                                 double radiance) {
  double sum = 0.0;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    const glm::dvec3 a = glm::normalize(verts[i] - x);
    const glm::dvec3 b = glm::normalize(verts[(i + 1) % verts.size()] - x);
    const glm::dvec3 c = glm::cross(a, b);
    const double lc = glm::length(c);
    if (!(lc > 0.0)) continue;
    sum += std::atan2(lc, glm::dot(a, b)) * glm::dot(n, c / lc);
  }
  return std::abs(0.5 * radiance * sum);
}

}  // namespace vsl::test
