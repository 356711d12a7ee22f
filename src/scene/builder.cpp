#include "scene/builder.h"

namespace vsl {

void add_quad(Scene& s, const glm::vec3 (&corners)[4], glm::vec3 normal, int material) {
  const auto base = std::uint32_t(s.vertices.size());
  for (const glm::vec3& p : corners) {
    Vertex v;
    v.position = p;
    v.normal = normal;
    s.vertices.push_back(v);
    s.bounds.extend(p);
  }
  s.primitives.push_back({std::uint32_t(s.indices.size()), 6, material});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(base + i);
}

void add_grid(Scene& s, glm::vec3 origin, glm::vec3 u, glm::vec3 v, int nu, int nv, int material) {
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  const auto base = std::uint32_t(s.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      Vertex x;
      x.position = origin + u * (float(i) / float(nu)) + v * (float(j) / float(nv));
      x.normal = n;
      x.uv = glm::vec2(float(i) / float(nu), float(j) / float(nv));
      x.tangent = glm::vec4(glm::normalize(u), 1.0f);
      s.vertices.push_back(x);
      s.bounds.extend(x.position);
    }
  const std::uint32_t first = std::uint32_t(s.indices.size());
  const auto at = [&](int i, int j) { return base + std::uint32_t(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      for (std::uint32_t k : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
        s.indices.push_back(k);
  s.primitives.push_back({first, std::uint32_t(s.indices.size()) - first, material});
}

}  // namespace vsl
