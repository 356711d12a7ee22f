// Draco encoding, for the tests' and fuzz seeds' fixtures (the loader only
// decodes): the libraries' own encoder, independent of vsl's decoding.
#include <cmath>
#include <cstring>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include "draco/draco_codec.h"

namespace vsl::draco_codec {

std::string encode(std::size_t points, const std::vector<std::uint32_t>& indices,
                   std::vector<EncodeAttribute>* attributes, std::vector<unsigned char>* out) {
  draco::Mesh mesh;
  mesh.set_num_points(std::uint32_t(points));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
    mesh.AddFace({draco::PointIndex(indices[t]), draco::PointIndex(indices[t + 1]), draco::PointIndex(indices[t + 2])});
  draco::Encoder enc;
  for (EncodeAttribute& a : *attributes) {
    using K = EncodeAttribute::Kind;
    const draco::GeometryAttribute::Type type =
        a.kind == K::Position ? draco::GeometryAttribute::POSITION
        : a.kind == K::Normal ? draco::GeometryAttribute::NORMAL
        : a.kind == K::TexCoord ? draco::GeometryAttribute::TEX_COORD
        : a.kind == K::Color  ? draco::GeometryAttribute::COLOR
                              : draco::GeometryAttribute::GENERIC;
    if (a.values.size() != points * std::size_t(a.components)) return "attribute size mismatch";
    const int size = a.as_bytes ? 1 : 4;
    draco::GeometryAttribute ga;
    ga.Init(type, nullptr, std::uint8_t(a.components), a.as_bytes ? draco::DT_UINT8 : draco::DT_FLOAT32, a.as_bytes,
            a.components * size, 0);
    const int id = mesh.AddAttribute(ga, true, std::uint32_t(points));
    std::vector<unsigned char> value(std::size_t(a.components * size));
    for (std::size_t i = 0; i < points; ++i) {
      for (int j = 0; j < a.components; ++j) {
        const float f = a.values[i * std::size_t(a.components) + std::size_t(j)];
        if (a.as_bytes) value[std::size_t(j)] = static_cast<unsigned char>(std::lround(std::fmin(std::fmax(f, 0.0f), 1.0f) * 255.0f));
        else std::memcpy(&value[std::size_t(j) * 4], &f, 4);
      }
      mesh.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(std::uint32_t(i)), value.data());
    }
    a.id = mesh.attribute(id)->unique_id();
    if (a.bits > 0) enc.SetAttributeQuantization(type, a.bits);
  }
  draco::EncoderBuffer buf;
  const draco::Status st = enc.EncodeMeshToBuffer(mesh, &buf);
  if (!st.ok()) return "Draco: " + st.error_msg_string();
  out->assign(buf.data(), buf.data() + buf.size());
  return "";
}

}  // namespace vsl::draco_codec
