// KHR_draco_mesh_compression: each compressed primitive is decoded (through
// src/draco, which keeps Draco's symbols private) into a new buffer of float
// attributes and 32-bit indices, and its accessors are pointed at it, so that
// validation and read_primitive see a plain file.
#include <cstring>
#include <map>

#include "draco/draco_codec.h"
#include "scene/gltf_internal.h"

namespace vsl::gltf {
namespace {

// Appends bytes as a new buffer and a bufferView over all of it.
template <class T>
int add_view(tinygltf::Model* model, JsonFacts* facts, const std::vector<T>& values) {
  tinygltf::Buffer b;
  b.data.resize(values.size() * sizeof(T));
  std::memcpy(b.data.data(), values.data(), b.data.size());
  tinygltf::BufferView v;
  v.buffer = int(model->buffers.size());
  v.byteLength = b.data.size();
  facts->buffer_lengths.push_back(b.data.size());
  facts->placeholder.push_back(0);
  model->buffers.push_back(std::move(b));
  model->bufferViews.push_back(v);
  return int(model->bufferViews.size() - 1);
}

// Points an accessor at a whole new view of tightly packed elements.
void retarget(tinygltf::Accessor* a, int view, int component_type) {
  a->bufferView = view;
  a->byteOffset = 0;
  a->componentType = component_type;
  a->normalized = false;
}

}  // namespace

void decode_draco(const Ctx& ctx, JsonFacts* facts, tinygltf::Model* model) {
  // An accessor two Draco primitives share must decode from the same data.
  std::map<int, std::pair<std::uint64_t, std::int64_t>> decoded;  // accessor -> (view, id or -1)
  for (const DracoPrimitive& d : facts->draco) {
    const std::string where = prim_name(d.mesh, d.prim);
    auto fail = [&](auto&&... what) { ctx.fail(where, "KHR_draco_mesh_compression: ", what...); };
    if (d.mesh >= model->meshes.size() || d.prim >= model->meshes[d.mesh].primitives.size() ||
        d.view >= model->bufferViews.size())
      fail("tinygltf dropped the primitive or its bufferView");
    tinygltf::Primitive& prim = model->meshes[d.mesh].primitives[d.prim];
    const tinygltf::BufferView& view = model->bufferViews[std::size_t(d.view)];
    // check_compression checked the view's range against the declared length.
    const unsigned char* bytes = model->buffers[std::size_t(view.buffer)].data.data() + view.byteOffset;

    std::vector<int> accessors;
    std::vector<draco_codec::Attribute> attrs;
    for (const auto& [attr, id] : d.attributes) {
      const int index = prim.attributes.at(attr);  // check_compression: the primitive has it
      if (index < 0 || std::size_t(index) >= model->accessors.size())
        fail("attribute ", attr, " accessor ", index, " out of range (", model->accessors.size(), " accessors)");
      const tinygltf::Accessor& acc = model->accessors[std::size_t(index)];
      const int comps = tinygltf::GetNumComponentsInType(std::uint32_t(acc.type));
      if (comps < 1 || comps > 4) fail("attribute ", attr, ": accessor ", index, " is not SCALAR or VECn");
      accessors.push_back(index);
      draco_codec::Attribute a;
      a.id = std::uint32_t(id);
      a.components = comps;
      a.normalized = acc.normalized;
      attrs.push_back(std::move(a));
    }
    draco_codec::Mesh mesh;
    const std::string why =
        draco_codec::decode(bytes, view.byteLength, kMaxVertices, kMaxIndices / 3, &mesh, &attrs);
    if (!why.empty()) fail("bufferView ", d.view, ": ", why);

    for (std::size_t k = 0; k < attrs.size(); ++k) {
      const int index = accessors[k];
      const auto key = std::make_pair(d.view, std::int64_t(attrs[k].id));
      if (const auto it = decoded.find(index); it != decoded.end()) {
        if (it->second != key) fail("accessor ", index, " is decoded from two different Draco attributes");
        continue;
      }
      tinygltf::Accessor& acc = model->accessors[std::size_t(index)];
      if (acc.count != mesh.points)
        fail("attribute ", d.attributes[k].first, ": accessor ", index, " has count ", acc.count,
             ", the Draco data has ", mesh.points, " points");
      retarget(&acc, add_view(model, facts, attrs[k].values), TINYGLTF_COMPONENT_TYPE_FLOAT);
      decoded.emplace(index, key);
    }

    // The faces are the primitive's indices (a new accessor when it has none).
    if (d.indices >= 0) prim.indices = int(d.indices);
    if (prim.indices < 0) {
      tinygltf::Accessor a;
      a.type = TINYGLTF_TYPE_SCALAR;
      a.count = mesh.indices.size();
      model->accessors.push_back(a);
      prim.indices = int(model->accessors.size() - 1);
    } else if (std::size_t(prim.indices) >= model->accessors.size()) {
      fail("indices accessor ", prim.indices, " out of range (", model->accessors.size(), " accessors)");
    } else if (model->accessors[std::size_t(prim.indices)].count != mesh.indices.size()) {
      fail("indices accessor ", prim.indices, " has count ", model->accessors[std::size_t(prim.indices)].count,
           ", the Draco data has ", mesh.indices.size() / 3, " triangles");
    }
    const auto key = std::make_pair(d.view, std::int64_t(-1));
    if (const auto it = decoded.find(prim.indices); it != decoded.end()) {
      if (it->second != key) fail("indices accessor ", prim.indices, " is decoded from two different Draco meshes");
      continue;
    }
    retarget(&model->accessors[std::size_t(prim.indices)], add_view(model, facts, mesh.indices),
             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    decoded.emplace(prim.indices, key);
  }
}

}  // namespace vsl::gltf
