// load_gltf: read and validate the file, then walk the node hierarchy of the
// chosen scene, placing meshes, cameras and lights in world space.
#include "scene/gltf_loader.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/gltf_internal.h"

namespace vsl {
namespace {

using namespace vsl::gltf;

glm::dmat4 local_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[std::size_t(c * 4 + r)];  // column-major
    return m;
  }
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)  // glTF stores x, y, z, w; validated non-zero
    m *= glm::mat4_cast(glm::normalize(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r]) || std::fabs(m[c][r]) > 1e30) return false;
  return true;
}

glm::vec3 world_point(const glm::dmat4& m) { return glm::vec3(m[3]); }

// The world direction of local -Z, or false when the transform collapses it.
bool world_forward(const glm::dmat4& m, glm::vec3* out) {
  const glm::dvec3 f = -glm::dvec3(m[2]);
  const double len = glm::length(f);
  if (!(len > 1e-12)) return false;
  *out = glm::vec3(f / len);
  return true;
}

// The roots to draw: the default scene, else scene 0, else every parentless node.
std::vector<int> roots(const tinygltf::Model& m) {
  if (!m.scenes.empty()) return m.scenes[std::size_t(m.defaultScene >= 0 ? m.defaultScene : 0)].nodes;
  std::vector<char> child(m.nodes.size(), 0);
  for (const tinygltf::Node& n : m.nodes)
    for (int c : n.children) child[std::size_t(c)] = 1;
  std::vector<int> out;
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (!child[i]) out.push_back(int(i));
  return out;
}

Camera make_camera(const Ctx& ctx, const tinygltf::Model& m, int node, const glm::dmat4& world) {
  const tinygltf::Camera& c = m.cameras[std::size_t(m.nodes[std::size_t(node)].camera)];
  Camera cam;
  cam.name = !c.name.empty() ? c.name : m.nodes[std::size_t(node)].name;
  cam.position = world_point(world);
  glm::vec3 f;
  const glm::vec3 up(glm::dmat3(world) * glm::dvec3(0.0, 1.0, 0.0));
  if (!world_forward(world, &f)) ctx.fail(name("node", node), "camera transform is degenerate");
  const glm::vec3 u = up - f * glm::dot(f, up);  // up, made orthogonal to forward
  if (!(glm::length(u) > 1e-6f * glm::length(up))) ctx.fail(name("node", node), "camera transform is degenerate");
  cam.forward = f;
  cam.up = glm::normalize(u);
  cam.yfov = float(c.perspective.yfov);
  cam.znear = float(c.perspective.znear);
  cam.zfar = float(c.perspective.zfar);  // 0 when absent: infinite
  cam.from_file = true;
  return cam;
}

PunctualLight make_light(const Ctx& ctx, const tinygltf::Model& m, int node, const glm::dmat4& world) {
  const tinygltf::Light& l = m.lights[std::size_t(node_light(m.nodes[std::size_t(node)]))];
  PunctualLight out;
  out.name = !l.name.empty() ? l.name : m.nodes[std::size_t(node)].name;
  out.type = l.type == "spot"          ? PunctualLight::Type::Spot
             : l.type == "directional" ? PunctualLight::Type::Directional
                                       : PunctualLight::Type::Point;
  out.position = world_point(world);
  if (!world_forward(world, &out.direction) && out.type != PunctualLight::Type::Point)
    ctx.fail(name("node", node), "light transform is degenerate");
  if (l.color.size() == 3) out.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
  out.intensity = float(l.intensity);
  out.range = float(l.range);
  if (out.type == PunctualLight::Type::Spot) {
    out.inner_cone = float(l.spot.innerConeAngle);
    out.outer_cone = float(l.spot.outerConeAngle);
  }
  return out;
}

}  // namespace

Scene load_gltf(const std::string& path) {
  const Ctx ctx{path};
  tinygltf::Model model;
  JsonFacts facts;
  read_model(ctx, &model, &facts);
  decode_meshopt(ctx, facts, &model);
  decode_draco(ctx, &facts, &model);
  validate_model(ctx, model, facts);

  Scene scene;
  scene.source = path;
  convert_materials(ctx, model, &scene);
  int default_material = -1;  // appended on first use

  // Iterative pre-order walk: a deep chain of nodes must not overflow the stack.
  struct Item {
    int node;
    glm::dmat4 parent;
  };
  std::vector<Item> stack;
  const std::vector<int> top = roots(model);
  for (auto it = top.rbegin(); it != top.rend(); ++it) stack.push_back({*it, glm::dmat4(1.0)});
  LocalPrimitive prim;
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const tinygltf::Node& node = model.nodes[std::size_t(item.node)];
    const glm::dmat4 world = item.parent * local_matrix(node);
    if (!finite(world)) ctx.fail(name("node", item.node), "world transform overflows");

    if (node.mesh >= 0) {
      const tinygltf::Mesh& mesh = model.meshes[std::size_t(node.mesh)];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        if (!read_primitive(ctx, model, node.mesh, int(p), &prim)) continue;
        int material = mesh.primitives[p].material;
        if (material < 0) {
          if (default_material < 0) {
            Material m;  // glTF's default: white, metallic 1, roughness 1
            m.name = "default";
            scene.materials.push_back(m);
            default_material = int(scene.materials.size() - 1);
          }
          material = default_material;
        }
        // A texture that reads a UV set the primitive lacks (the glTF
        // validator's error, but files have it): UV (0, 0), with a warning.
        const Material& mat = scene.materials[std::size_t(material)];
        const std::pair<const char*, const TextureRef*> slots[] = {
            {"baseColorTexture", &mat.base_color_texture}, {"metallicRoughnessTexture", &mat.metallic_roughness_texture},
            {"normalTexture", &mat.normal_texture}, {"emissiveTexture", &mat.emissive_texture}};
        for (const auto& [role, ref] : slots)
          if (ref->present() && (ref->texcoord == 1 ? prim.uvs1.empty() : prim.uvs.empty()))
            scene.warnings.push_back(cat(ctx.path, ": ", prim_name(std::size_t(node.mesh), p), ": material ", material,
                                         "'s ", role, " reads TEXCOORD_", ref->texcoord,
                                         ", which the primitive does not have: its texel at UV (0, 0) is used"));
        append_primitive(ctx, prim, world, material, &scene);
      }
    }
    if (node.camera >= 0 && model.cameras[std::size_t(node.camera)].type == "perspective")
      scene.cameras.push_back(make_camera(ctx, model, item.node, world));
    if (node_light(node) >= 0) scene.lights.push_back(make_light(ctx, model, item.node, world));
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
      stack.push_back({*it, world});
  }

  for (const Vertex& v : scene.vertices) scene.bounds.extend(v.position);
  if (scene.cameras.empty()) scene.cameras.push_back(default_camera(scene.bounds));
  return scene;
}

}  // namespace vsl
