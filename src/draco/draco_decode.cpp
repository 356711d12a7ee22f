// Draco decoding: the mesh's faces and the requested attributes as floats.
#include <cstring>
#include <limits>
#include <memory>
#include <type_traits>

#include <draco/compression/decode.h>

#include "draco/draco_codec.h"

namespace vsl::draco_codec {
namespace {

// Component j of a raw value, as glTF reads it.
bool component(const std::uint8_t* p, draco::DataType t, int j, bool normalized, double* out) {
  auto get = [&](auto zero) {
    using T = decltype(zero);
    T v;
    std::memcpy(&v, p + std::size_t(j) * sizeof v, sizeof v);
    double d = double(v);
    if constexpr (std::is_integral_v<T>) {
      if (normalized) d = std::max(d / double(std::numeric_limits<T>::max()), -1.0);
    }
    *out = d;
    return true;
  };
  switch (t) {
    case draco::DT_INT8: return get(std::int8_t{});
    case draco::DT_UINT8: return get(std::uint8_t{});
    case draco::DT_INT16: return get(std::int16_t{});
    case draco::DT_UINT16: return get(std::uint16_t{});
    case draco::DT_INT32: return get(std::int32_t{});
    case draco::DT_UINT32: return get(std::uint32_t{});
    case draco::DT_FLOAT32: return get(float{});
    case draco::DT_FLOAT64: return get(double{});
    default: return false;
  }
}

std::string read(const draco::Mesh& mesh, Attribute* a) {
  const draco::PointAttribute* att = mesh.GetAttributeByUniqueId(a->id);
  if (!att) return "the Draco data has no attribute with id " + std::to_string(a->id);
  if (att->num_components() != a->components)
    return "the Draco attribute with id " + std::to_string(a->id) + " has " + std::to_string(att->num_components()) +
           " components, the accessor " + std::to_string(a->components);
  const std::size_t points = mesh.num_points(), stride = std::size_t(att->byte_stride());
  const std::size_t size = att->buffer() ? std::size_t(att->buffer()->data_size()) : 0;
  a->values.assign(points * std::size_t(a->components), 0.0f);
  for (std::size_t i = 0; i < points; ++i) {
    const std::size_t value = att->mapped_index(draco::PointIndex(std::uint32_t(i))).value();
    const std::size_t at = std::size_t(att->GetBytePos(draco::AttributeValueIndex(std::uint32_t(value))));
    if (value >= att->size() || at + stride > size)
      return "point " + std::to_string(i) + " has no value of attribute " + std::to_string(a->id);
    for (int j = 0; j < a->components; ++j) {
      double d = 0.0;
      if (!component(att->buffer()->data() + at, att->data_type(), j, a->normalized, &d))
        return "attribute " + std::to_string(a->id) + " has an unsupported Draco data type";
      a->values[i * std::size_t(a->components) + std::size_t(j)] = float(d);
    }
  }
  return "";
}

}  // namespace

std::string decode(const unsigned char* data, std::size_t size, std::size_t max_points, std::size_t max_triangles,
                   Mesh* mesh, std::vector<Attribute>* attributes) {
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&in);
  if (!result.ok()) return "Draco: " + result.status().error_msg_string();
  const std::unique_ptr<draco::Mesh> m = std::move(result).value();
  const std::size_t points = m->num_points(), faces = m->num_faces();
  if (points == 0 || faces == 0) return "the Draco data has no triangles";
  if (points > max_points || faces > max_triangles)
    return std::to_string(points) + " points and " + std::to_string(faces) + " triangles exceed the limits of " +
           std::to_string(max_points) + " and " + std::to_string(max_triangles);
  mesh->points = points;
  mesh->indices.resize(faces * 3);
  for (std::size_t f = 0; f < faces; ++f)
    for (int k = 0; k < 3; ++k)
      mesh->indices[f * 3 + std::size_t(k)] = m->face(draco::FaceIndex(std::uint32_t(f)))[k].value();
  for (Attribute& a : *attributes)
    if (std::string why = read(*m, &a); !why.empty()) return why;
  return "";
}

}  // namespace vsl::draco_codec
