// EXT_meshopt_compression: each compressed bufferView is decoded with
// meshoptimizer into the range the view itself describes, so that accessors,
// validation and every later stage read plain bytes.
#include <cstring>

#include <meshoptimizer.h>

#include "scene/gltf_internal.h"

namespace vsl::gltf {

void decode_meshopt(const Ctx& ctx, const JsonFacts& facts, tinygltf::Model* model) {
  std::vector<unsigned char> out;
  for (const MeshoptView& m : facts.meshopt) {
    // check_compression checked both ranges against the declared lengths,
    // which read_model made sure the buffers hold.
    if (m.view >= model->bufferViews.size() || m.buffer >= model->buffers.size())
      ctx.fail(name("bufferView", m.view), "EXT_meshopt_compression: tinygltf dropped the bufferView");
    const tinygltf::BufferView& view = model->bufferViews[std::size_t(m.view)];
    const unsigned char* src = model->buffers[std::size_t(m.buffer)].data.data() + m.byte_offset;
    const std::size_t count = std::size_t(m.count), stride = std::size_t(m.byte_stride);
    out.assign(count * stride, 0);  // not in place: the source may share the buffer
    int rc = 0;
    switch (m.mode) {
      case MeshoptView::Mode::Attributes:
        rc = meshopt_decodeVertexBuffer(out.data(), count, stride, src, std::size_t(m.byte_length));
        break;
      case MeshoptView::Mode::Triangles:
        rc = meshopt_decodeIndexBuffer(out.data(), count, stride, src, std::size_t(m.byte_length));
        break;
      case MeshoptView::Mode::Indices:
        rc = meshopt_decodeIndexSequence(out.data(), count, stride, src, std::size_t(m.byte_length));
        break;
    }
    if (rc != 0)
      ctx.fail(name("bufferView", m.view), "EXT_meshopt_compression: the compressed data is corrupt ",
               "or truncated (meshoptimizer error ", rc, ")");
    switch (m.filter) {
      case MeshoptView::Filter::None: break;
      case MeshoptView::Filter::Octahedral: meshopt_decodeFilterOct(out.data(), count, stride); break;
      case MeshoptView::Filter::Quaternion: meshopt_decodeFilterQuat(out.data(), count, stride); break;
      case MeshoptView::Filter::Exponential: meshopt_decodeFilterExp(out.data(), count, stride); break;
    }
    std::vector<unsigned char>& dst = model->buffers[std::size_t(view.buffer)].data;
    std::memcpy(dst.data() + view.byteOffset, out.data(), out.size());
  }
}

}  // namespace vsl::gltf
