#include "scene/scene.h"

#include <algorithm>
#include <cmath>

#include "scene/surface_material.h"

namespace vsl {

bool Scene::any_anisotropy() const {
  for (const Material& m : materials)
    if (m.anisotropic()) return true;
  return false;
}

bool Scene::has_light() const {
  if (!lights.empty() || environment.present()) return true;
  for (const Material& m : materials)
    if (m.emissive()) return true;
  return false;
}

bool Scene::any_texture() const {
  for (const Material& m : materials)
    if (m.textured()) return true;
  return false;
}

namespace {

// The mean of material m's emission over triangle tri: the centroids of the
// n^2 equal sub-triangles of its barycentric grid, n from the texels the
// triangle covers.
glm::vec3 mean_emission(const Scene& scene, const Material& m, std::uint32_t tri) {
  if (!m.emissive_texture.present()) return m.emission;
  const Texture& tex = scene.textures[std::size_t(m.emissive_texture.texture)];
  const Vertex& A = scene.vertices[scene.indices[3 * std::size_t(tri)]];
  const Vertex& B = scene.vertices[scene.indices[3 * std::size_t(tri) + 1]];
  const Vertex& C = scene.vertices[scene.indices[3 * std::size_t(tri) + 2]];
  const TextureRef& ref = m.emissive_texture;
  auto uv = [&](const Vertex& v) { return ref.map(ref.texcoord == 1 ? v.uv1 : v.uv); };
  const glm::vec2 a = uv(A), b = uv(B), c = uv(C);
  const double texels = 0.5 * std::abs(double((b - a).x) * (c - a).y - double((b - a).y) * (c - a).x) *
                        double(tex.width) * tex.height;
  // n^2 equal sub-triangles, one sample each: at least 2 per texel, 16 to 4096.
  const int n = int(std::clamp(std::ceil(std::sqrt(2.0 * std::max(texels, 1.0))), 4.0, 64.0));
  glm::dvec3 sum(0.0);
  int count = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      // The upward sub-triangle (i, j) and, when it exists, the downward one.
      for (int k = 0; k < (i + j + 1 < n ? 2 : 1); ++k) {
        const float b1 = k == 0 ? (i + 1.0f / 3.0f) / n : (i + 2.0f / 3.0f) / n;
        const float b2 = k == 0 ? (j + 1.0f / 3.0f) / n : (j + 2.0f / 3.0f) / n;
        SurfaceAttributes at;
        const float b0 = 1.0f - b1 - b2;
        at.uv0 = b0 * A.uv + b1 * B.uv + b2 * C.uv;
        at.uv1 = b0 * A.uv1 + b1 * B.uv1 + b2 * C.uv1;
        sum += glm::dvec3(emission_at(scene, m, at));
        ++count;
      }
    }
  return glm::vec3(sum / double(std::max(count, 1)));
}

}  // namespace

std::vector<EmissiveTriangle> emissive_triangles(const Scene& scene) {
  std::vector<EmissiveTriangle> out;
  for (const Primitive& prim : scene.primitives) {
    const Material& m = scene.materials[prim.material];
    if (!m.emissive()) continue;
    for (std::uint32_t i = prim.first_index; i + 2 < prim.first_index + prim.index_count; i += 3) {
      const glm::vec3 a = scene.vertices[scene.indices[i]].position;
      const glm::vec3 b = scene.vertices[scene.indices[i + 1]].position;
      const glm::vec3 c = scene.vertices[scene.indices[i + 2]].position;
      const float area = 0.5f * glm::length(glm::cross(b - a, c - a));
      if (!(area > 0.0f)) continue;  // degenerate: emits nothing
      EmissiveTriangle t;
      t.triangle = i / 3;
      t.material = prim.material;
      t.area = area;
      t.mean_emission = mean_emission(scene, m, t.triangle);
      if (!(t.mean_emission.x > 0.0f || t.mean_emission.y > 0.0f || t.mean_emission.z > 0.0f)) continue;  // black
      t.power = float(M_PI) * area * t.mean_emission * (m.double_sided ? 2.0f : 1.0f);
      out.push_back(t);
    }
  }
  return out;
}

Camera default_camera(const Bounds& bounds) {
  Camera cam;
  const glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
  const float r = bounds.empty() ? 1.0f : std::max(bounds.radius(), 1e-6f);
  // Distance at which the bounding sphere fits the vertical field of view.
  const float dist = r / std::sin(0.5f * cam.yfov);
  cam.position = c + glm::vec3(0.0f, 0.0f, dist);
  cam.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  cam.znear = std::max(1e-4f * dist, dist - 2.0f * r) * 0.5f;
  cam.zfar = 0.0f;
  return cam;
}

}  // namespace vsl
