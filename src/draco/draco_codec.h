// Draco mesh coding behind a narrow interface. Debian's libdraco bundles its
// own tinygltf, whose symbols would override libtinygltf's in any binary that
// links Draco directly; this wrapper is a shared library that keeps all of
// Draco's symbols (and its tinygltf) private and exports only these calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#define VSL_DRACO_API __attribute__((visibility("default")))

namespace vsl::draco_codec {

// One attribute to read: Draco's unique id, how many components the glTF
// accessor has, and whether its integers are normalized (glTF's rule:
// c / max, signed ones clamped at -1). values: points x components floats.
struct Attribute {
  std::uint32_t id = 0;
  int components = 0;
  bool normalized = false;
  std::vector<float> values;
};

struct Mesh {
  std::size_t points = 0;
  std::vector<std::uint32_t> indices;  // 3 per triangle
};

// Decodes a Draco triangle mesh and the requested attributes. Returns "" on
// success, else why not (corrupt data, a missing attribute, a mesh over the
// limits); nothing is allocated for a mesh over the limits.
VSL_DRACO_API std::string decode(const unsigned char* data, std::size_t size, std::size_t max_points,
                                 std::size_t max_triangles, Mesh* mesh, std::vector<Attribute>* attributes);

// An attribute to encode, given as floats (points x components). as_bytes:
// stored as normalized unsigned bytes (colours). bits: quantization, 0 = none.
struct EncodeAttribute {
  enum class Kind { Position, Normal, TexCoord, Color, Generic };
  Kind kind = Kind::Generic;
  int components = 0;
  bool as_bytes = false;
  int bits = 0;
  std::vector<float> values;
  std::uint32_t id = 0;  // set by encode: the unique id to name in glTF
};

// Encodes a triangle mesh. Returns "" on success, else why not.
VSL_DRACO_API std::string encode(std::size_t points, const std::vector<std::uint32_t>& indices,
                                 std::vector<EncodeAttribute>* attributes, std::vector<unsigned char>* out);

}  // namespace vsl::draco_codec
