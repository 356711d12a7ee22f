// The scene model: world-space triangle meshes, flat materials, cameras and
// lights. Everything is flattened out of the glTF node hierarchy at load time
// so that the rasterizer, the ray tracer and the tests see the same data.
// Units follow glTF: metres, radiance for emission, candela (point/spot) and
// lux (directional) treated as radiometric W/sr and W/m^2.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/environment.h"

namespace vsl {

struct Vertex {
  glm::vec3 position{0.0f};  // world space
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // world space, unit
  glm::vec2 uv{0.0f};                  // TEXCOORD_0
  glm::vec4 tangent{1.0f, 0.0f, 0.0f, 1.0f};  // xyz world unit, w = bitangent sign
  glm::vec2 uv1{0.0f};                 // TEXCOORD_1
  glm::vec4 color{1.0f};               // COLOR_0, linear RGBA (white when absent)
};

// A texture a material samples (glTF textureInfo): which texture, which UV
// set, and KHR_texture_transform as an affine map of the UVs,
// u' = dot(row_u, (u, v, 1)), v' = dot(row_v, (u, v, 1)).
struct TextureRef {
  int texture = -1;  // index into Scene::textures; -1 = none
  int texcoord = 0;  // 0: TEXCOORD_0, 1: TEXCOORD_1
  glm::vec3 row_u{1.0f, 0.0f, 0.0f};
  glm::vec3 row_v{0.0f, 1.0f, 0.0f};
  bool present() const { return texture >= 0; }
  glm::vec2 map(glm::vec2 uv) const {
    return {row_u.x * uv.x + row_u.y * uv.y + row_u.z, row_v.x * uv.x + row_v.y * uv.y + row_v.z};
  }
};

enum class AlphaMode { Opaque, Mask, Blend };

// glTF metallic-roughness material with the extensions vsl models.
struct Material {
  std::string name;
  glm::vec4 base_color{1.0f};   // linear RGBA factor
  TextureRef base_color_texture;          // sRGB; RGB times the factor, A the alpha
  TextureRef metallic_roughness_texture;  // linear; B metallic, G roughness, times the factors
  TextureRef normal_texture;              // linear tangent-space normal
  float normal_scale = 1.0f;              // normalTexture.scale: scales the map's x and y
  TextureRef emissive_texture;            // sRGB, times emission
  AlphaMode alpha_mode = AlphaMode::Opaque;
  float alpha_cutoff = 0.5f;              // MASK: texels with alpha below it are holes
  float metallic = 1.0f;
  float roughness = 1.0f;       // perceptual; alpha = roughness^2
  glm::vec3 emission{0.0f};     // emissiveFactor * KHR_materials_emissive_strength
  float anisotropy_strength = 0.0f;  // KHR_materials_anisotropy, [0, 1]
  float anisotropy_rotation = 0.0f;  // radians, in the tangent plane
  float ior = 1.5f;                  // KHR_materials_ior
  float specular = 1.0f;             // KHR_materials_specular factor
  glm::vec3 specular_color{1.0f};    // KHR_materials_specular colour factor
  bool double_sided = false;

  bool emissive() const { return emission.x > 0.0f || emission.y > 0.0f || emission.z > 0.0f; }
  bool anisotropic() const { return anisotropy_strength > 0.0f; }
  bool textured() const {
    return base_color_texture.present() || metallic_roughness_texture.present() || normal_texture.present() ||
           emissive_texture.present();
  }
};

// How texture coordinates outside [0, 1] address the image (glTF sampler
// wrapS / wrapT).
enum class Wrap { Repeat, Clamp, Mirror };

// An 8-bit RGBA image decoded from the file, with its sampler's addressing.
// The bytes are raw: sRGB or linear is the role's (TextureRef) business.
struct Texture {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4
  Wrap wrap_s = Wrap::Repeat;
  Wrap wrap_t = Wrap::Repeat;
};

// A run of triangles sharing one material. Indices are absolute into
// Scene::vertices.
struct Primitive {
  std::uint32_t first_index = 0;  // into Scene::indices
  std::uint32_t index_count = 0;  // multiple of 3
  int material = 0;               // into Scene::materials (a default is appended when needed)
};

// A pinhole camera (glTF perspective). The image aspect comes from --res.
struct Camera {
  std::string name;
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  // unit
  glm::vec3 up{0.0f, 1.0f, 0.0f};        // unit, orthogonal to forward
  float yfov = 0.6861f;                  // radians (39.31 degrees)
  float znear = 0.01f;
  float zfar = 0.0f;  // 0 = infinite
  bool from_file = false;
};

// KHR_lights_punctual.
struct PunctualLight {
  enum class Type { Point, Spot, Directional };
  std::string name;
  Type type = Type::Point;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit, the way the light travels
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float inner_cone = 0.0f;  // radians
  float outer_cone = 0.7853982f;
  float range = 0.0f;  // 0 = infinite; vsl ignores range (physical falloff)
};

struct Bounds {
  glm::vec3 lo{1e30f};
  glm::vec3 hi{-1e30f};
  void extend(const glm::vec3& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  bool empty() const { return lo.x > hi.x; }
  glm::vec3 center() const { return 0.5f * (lo + hi); }
  float radius() const { return empty() ? 0.0f : 0.5f * glm::length(hi - lo); }
};

struct Scene {
  std::string source;  // the path it came from, or the built-in name
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<Primitive> primitives;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Camera> cameras;  // in node order; cameras[0] is used
  std::vector<PunctualLight> lights;
  Environment environment;  // light from infinitely far away (--env, --sky); none by default
  Bounds bounds;
  // One line each, "<path>: <object>: <what is approximated>": what the file
  // asks for that vsl loads but does not model (the commands print them).
  std::vector<std::string> warnings;

  std::size_t triangle_count() const { return indices.size() / 3; }
  // Whether anything emits: emissive materials, punctual lights, an environment.
  bool has_light() const;
  bool any_anisotropy() const;
  bool any_texture() const;
};

// A triangle whose material emits: the area lights.
struct EmissiveTriangle {
  std::uint32_t triangle = 0;  // index of the triangle (indices[3*t .. 3*t+2])
  int material = 0;
  float area = 0.0f;
  glm::vec3 mean_emission{0.0f};  // radiance averaged over the triangle (its emissive texture integrated)
  glm::vec3 power{0.0f};  // pi * area * mean_emission (one side; doubled if double-sided)
};

// The emitting triangles: those whose material emits and whose mean
// radiance is not black. A textured emitter's mean comes from a stratified
// quadrature of at least two samples per texel it covers (16 to 4096 per
// triangle), so light sampling follows the texture's power.
std::vector<EmissiveTriangle> emissive_triangles(const Scene& scene);

// The camera that frames the whole scene when the file has none: looking down
// -Z at the bounding sphere, glTF's default orientation.
Camera default_camera(const Bounds& bounds);

}  // namespace vsl
