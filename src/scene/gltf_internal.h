// Shared by the gltf_*.cpp files only: the error context, checked arithmetic
// and the stages of load_gltf (read -> validate -> convert).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include "core/error.h"
#include "scene/scene.h"

namespace vsl::gltf {

// The extensions vsl understands; any other in extensionsRequired is refused.
inline constexpr const char* kSupportedExtensions[] = {
    "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_anisotropy",
    "KHR_materials_ior", "KHR_materials_specular", "KHR_texture_transform",
    "KHR_mesh_quantization", "KHR_draco_mesh_compression", "EXT_meshopt_compression"};

// Caps that keep a small hostile file (e.g. one mesh instanced by many nodes)
// from exhausting memory.
inline constexpr std::uint64_t kMaxFileBytes = 0x7fffffffu;  // tinygltf sizes are int
inline constexpr std::size_t kMaxVertices = std::size_t(1) << 26;
inline constexpr std::size_t kMaxIndices = std::size_t(1) << 27;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t(1) << 26;  // 8192 x 8192
// Bytes that decompression (meshopt fallback buffers) may allocate in all.
inline constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t(1) << 31;

// Replaces control characters (a URI may hold newlines) and caps the length,
// so that every message stays one readable line.
std::string one_line(const std::string& s);

// Names the file in every message: "<path>: <object>: <what>".
struct Ctx {
  std::string path;

  template <class... Args>
  [[noreturn]] void fail(const std::string& object, Args&&... what) const {
    throw Error(one_line(cat(path, ": ", object, ": ", std::forward<Args>(what)...)));
  }
};

inline std::string name(const char* kind, std::size_t i) { return cat(kind, ' ', i); }
inline std::string prim_name(std::size_t mesh, std::size_t prim) {
  return cat("mesh ", mesh, " primitive ", prim);
}

inline bool add_ok(std::uint64_t a, std::uint64_t b, std::uint64_t* out) {
  return !__builtin_add_overflow(a, b, out);
}
inline bool mul_ok(std::uint64_t a, std::uint64_t b, std::uint64_t* out) {
  return !__builtin_mul_overflow(a, b, out);
}

// EXT_meshopt_compression on a bufferView: where its compressed bytes lie and
// how they decode into the view's own range.
struct MeshoptView {
  enum class Mode { Attributes, Triangles, Indices };
  enum class Filter { None, Octahedral, Quaternion, Exponential };
  std::uint64_t view = 0;  // the bufferView decoded into
  std::uint64_t buffer = 0, byte_offset = 0, byte_length = 0, byte_stride = 0, count = 0;
  Mode mode = Mode::Attributes;
  Filter filter = Filter::None;
};

// KHR_draco_mesh_compression on a primitive: the bufferView holding the
// Draco bitstream, and the Draco attribute id of each glTF attribute.
struct DracoPrimitive {
  std::size_t mesh = 0, prim = 0;
  std::uint64_t view = 0;
  // The primitive's indices accessor, or -1. tinygltf refuses one without a
  // bufferView, so the JSON it parses has none and decode_draco restores it.
  std::int64_t indices = -1;
  std::vector<std::pair<std::string, std::uint64_t>> attributes;
};

// What the raw JSON says and tinygltf forgets or does not parse.
struct JsonFacts {
  std::vector<std::uint64_t> buffer_lengths;
  // Per buffer: a meshopt placeholder (no uri, not the GLB BIN chunk) whose
  // bytes only decompression provides.
  std::vector<char> placeholder;
  std::vector<MeshoptView> meshopt;
  std::vector<DracoPrimitive> draco;
  bool quantized = false;  // KHR_mesh_quantization declared
};

// gltf_file.cpp: reads the file, checks the GLB container and the JSON, runs
// tinygltf. Leaves a model whose buffers hold at least their declared bytes.
void read_model(const Ctx& ctx, tinygltf::Model* model, JsonFacts* facts);

// gltf_json.cpp: checks on the raw JSON that must happen before tinygltf
// parses it (it reads image bytes and casts integers without checking).
// Sets *for_tinygltf to a rewritten JSON when tinygltf cannot read the file's
// own: it refuses buffers without a uri (meshopt placeholders get one byte)
// and indices without a bufferView (Draco primitives lose theirs).
void check_json(const Ctx& ctx, const char* text, std::size_t size, bool glb,
                std::uint64_t glb_bin_size, const std::string& base_dir, JsonFacts* facts,
                std::string* for_tinygltf);

// gltf_meshopt.cpp: decodes every EXT_meshopt_compression bufferView into its
// own range of its buffer, so that later stages read plain bytes.
void decode_meshopt(const Ctx& ctx, const JsonFacts& facts, tinygltf::Model* model);
// gltf_draco.cpp: decodes every KHR_draco_mesh_compression primitive into new
// buffers and points its accessors at them (float attributes, 32-bit indices).
void decode_draco(const Ctx& ctx, JsonFacts* facts, tinygltf::Model* model);

// gltf_validate.cpp: every reference, range and number in the model, before
// any buffer byte is read.
void validate_model(const Ctx& ctx, const tinygltf::Model& model, const JsonFacts& facts);
// The light a node references through KHR_lights_punctual, or -1.
int node_light(const tinygltf::Node& node);
// Element size in bytes of an accessor (component size * component count).
std::uint64_t element_size(const tinygltf::Accessor& a);

// gltf_materials.cpp: Scene::materials mirrors model.materials; base colour
// textures are decoded into Scene::textures.
void convert_materials(const Ctx& ctx, const tinygltf::Model& model, Scene* scene);

// gltf_geometry.cpp: one primitive in its mesh's local space.
struct LocalPrimitive {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // empty: generate flat normals
  std::vector<glm::vec2> uvs;       // empty: none
  std::vector<glm::vec2> uvs1;      // TEXCOORD_1; empty: none
  std::vector<glm::vec4> colors;    // COLOR_0 as RGBA (A = 1 for VEC3); empty: white
  std::vector<glm::vec4> tangents;  // empty: generate
  std::vector<std::uint32_t> indices;
};
// Returns false for a primitive without POSITION (the spec says skip it).
bool read_primitive(const Ctx& ctx, const tinygltf::Model& model, int mesh, int prim,
                    LocalPrimitive* out);
// Transforms a primitive to world space and appends it to the scene.
void append_primitive(const Ctx& ctx, const LocalPrimitive& prim, const glm::dmat4& world,
                      int material, Scene* scene);

}  // namespace vsl::gltf
