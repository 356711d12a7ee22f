// The compressed-geometry extensions as the JSON states them: every index,
// size and enumerated value of EXT_meshopt_compression and
// KHR_draco_mesh_compression is checked here, before any byte is decoded.
#include "scene/gltf_json_util.h"

namespace vsl::gltf {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";
constexpr const char* kDraco = "KHR_draco_mesh_compression";

const json* extension(const json& o, const char* ext) {
  const json* e = member(o, "extensions");
  return e ? member(*e, ext) : nullptr;
}

std::uint64_t required_unsigned(const Ctx& ctx, const std::string& obj, const json& o, const char* key) {
  const json* v = member(o, key);
  if (!v || !v->is_number_unsigned()) ctx.fail(obj, key, " is missing or not a non-negative integer");
  return v->get<std::uint64_t>();
}

// A bufferView's buffer and byte range, checked against the declared lengths.
std::uint64_t view_buffer(const Ctx& ctx, const json& views, std::uint64_t v, const JsonFacts& facts) {
  const std::string obj = name("bufferView", v);
  const json& view = views[v];
  const std::uint64_t b = required_unsigned(ctx, obj, view, "buffer");
  if (b >= facts.buffer_lengths.size())
    ctx.fail(obj, "buffer ", b, " out of range (", facts.buffer_lengths.size(), " buffers)");
  const std::uint64_t offset = unsigned_or(view, "byteOffset", 0);
  const std::uint64_t length = required_unsigned(ctx, obj, view, "byteLength");
  std::uint64_t end = 0;
  if (!add_ok(offset, length, &end) || end > facts.buffer_lengths[b])
    ctx.fail(obj, "range [", offset, ", ", offset + length, ") exceeds buffer ", b, " (length ",
             facts.buffer_lengths[b], ")");
  return b;
}

MeshoptView meshopt_view(const Ctx& ctx, const json& view, const json& ext, std::uint64_t v,
                         const JsonFacts& facts) {
  const std::string obj = name("bufferView", v);
  auto fail = [&](auto&&... what) { ctx.fail(obj, kMeshopt, ": ", what...); };
  if (!ext.is_object()) fail("is not an object");
  MeshoptView m;
  m.view = v;
  m.buffer = required_unsigned(ctx, obj, ext, "buffer");
  m.byte_offset = unsigned_or(ext, "byteOffset", 0);
  m.byte_length = required_unsigned(ctx, obj, ext, "byteLength");
  m.byte_stride = required_unsigned(ctx, obj, ext, "byteStride");
  m.count = required_unsigned(ctx, obj, ext, "count");
  if (m.buffer >= facts.buffer_lengths.size())
    fail("buffer ", m.buffer, " out of range (", facts.buffer_lengths.size(), " buffers)");
  if (facts.placeholder[m.buffer])
    fail("its compressed bytes lie in buffer ", m.buffer, ", a fallback buffer without bytes of its own");
  std::uint64_t end = 0;
  if (m.byte_length < 1 || !add_ok(m.byte_offset, m.byte_length, &end) || end > facts.buffer_lengths[m.buffer])
    fail("range [", m.byte_offset, ", ", m.byte_offset + m.byte_length, ") exceeds buffer ", m.buffer,
         " (length ", facts.buffer_lengths[m.buffer], ")");

  const json* mode = member(ext, "mode");
  const std::string mode_s = mode && mode->is_string() ? mode->get<std::string>() : "";
  if (mode_s == "ATTRIBUTES") m.mode = MeshoptView::Mode::Attributes;
  else if (mode_s == "TRIANGLES") m.mode = MeshoptView::Mode::Triangles;
  else if (mode_s == "INDICES") m.mode = MeshoptView::Mode::Indices;
  else fail("mode must be ATTRIBUTES, TRIANGLES or INDICES");
  const json* filter = member(ext, "filter");
  const std::string filter_s = !filter ? "NONE" : filter->is_string() ? filter->get<std::string>() : "";
  if (filter_s == "NONE") m.filter = MeshoptView::Filter::None;
  else if (filter_s == "OCTAHEDRAL") m.filter = MeshoptView::Filter::Octahedral;
  else if (filter_s == "QUATERNION") m.filter = MeshoptView::Filter::Quaternion;
  else if (filter_s == "EXPONENTIAL") m.filter = MeshoptView::Filter::Exponential;
  else fail("filter must be NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");

  // The extension's validity rules, in its order.
  const std::uint64_t s = m.byte_stride;
  const json* parent_stride = member(view, "byteStride");
  if (parent_stride && !(parent_stride->is_number_unsigned() && parent_stride->get<std::uint64_t>() == s))
    fail("byteStride ", s, " differs from the bufferView's");
  std::uint64_t decoded = 0;
  if (!mul_ok(s, m.count, &decoded) || decoded != unsigned_or(view, "byteLength", 0))
    fail("byteStride ", s, " x count ", m.count, " is not the bufferView's byteLength ",
         unsigned_or(view, "byteLength", 0));
  if (m.mode == MeshoptView::Mode::Attributes && (s % 4 != 0 || s > 256))
    fail("ATTRIBUTES need a byteStride divisible by 4 and at most 256 (got ", s, ")");
  if (m.mode == MeshoptView::Mode::Triangles && m.count % 3 != 0)
    fail("TRIANGLES need a count divisible by 3 (got ", m.count, ")");
  if (m.mode != MeshoptView::Mode::Attributes && s != 2 && s != 4)
    fail(mode_s, " need a byteStride of 2 or 4 (got ", s, ")");
  if (m.mode != MeshoptView::Mode::Attributes && m.filter != MeshoptView::Filter::None)
    fail(mode_s, " take no filter (got ", filter_s, ")");
  if (m.filter == MeshoptView::Filter::Octahedral && s != 4 && s != 8)
    fail("OCTAHEDRAL needs a byteStride of 4 or 8 (got ", s, ")");
  if (m.filter == MeshoptView::Filter::Quaternion && s != 8)
    fail("QUATERNION needs a byteStride of 8 (got ", s, ")");
  if (m.filter == MeshoptView::Filter::Exponential && s % 4 != 0)
    fail("EXPONENTIAL needs a byteStride divisible by 4 (got ", s, ")");
  return m;
}

DracoPrimitive draco_primitive(const Ctx& ctx, const json& prim, const json& ext, std::size_t mi,
                               std::size_t pi, const json* views, const JsonFacts& facts) {
  const std::string obj = prim_name(mi, pi);
  auto fail = [&](auto&&... what) { ctx.fail(obj, kDraco, ": ", what...); };
  if (!ext.is_object()) fail("is not an object");
  DracoPrimitive d;
  d.mesh = mi;
  d.prim = pi;
  const json* bv = member(ext, "bufferView");
  if (!bv || !bv->is_number_unsigned()) fail("bufferView is missing or not a non-negative integer");
  d.view = bv->get<std::uint64_t>();
  if (const json* ind = member(prim, "indices")) {
    if (!ind->is_number_unsigned()) fail("indices is not an accessor index");
    d.indices = std::int64_t(ind->get<std::uint64_t>());  // check_integers: at most INT_MAX
  }
  if (!views || !views->is_array() || d.view >= views->size())
    fail("bufferView ", d.view, " out of range (", views && views->is_array() ? views->size() : 0,
         " bufferViews)");
  view_buffer(ctx, *views, d.view, facts);
  const json* attrs = member(ext, "attributes");
  if (!attrs || !attrs->is_object()) fail("attributes is missing or not an object");
  const json* own = member(prim, "attributes");  // check_primitives: an object
  for (auto it = attrs->begin(); it != attrs->end(); ++it) {
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() > 0xffffffffu)
      fail("attribute ", it.key(), " is not a Draco attribute id");
    if (!member(*own, it.key().c_str()))
      fail("attribute ", it.key(), " is not an attribute of the primitive");
    d.attributes.emplace_back(it.key(), it->get<std::uint64_t>());
  }
  return d;
}

}  // namespace

void check_compression(const Ctx& ctx, const json& root, JsonFacts* facts) {
  const json* views = member(root, "bufferViews");
  if (views && views->is_array()) {
    for (std::size_t v = 0; v < views->size(); ++v) {
      const json& view = (*views)[v];
      const json* ext = extension(view, kMeshopt);
      if (ext) {
        view_buffer(ctx, *views, v, *facts);  // the range it decodes into
        facts->meshopt.push_back(meshopt_view(ctx, view, *ext, v, *facts));
        continue;
      }
      const json* b = member(view, "buffer");
      if (b && b->is_number_unsigned() && b->get<std::uint64_t>() < facts->placeholder.size() &&
          facts->placeholder[b->get<std::size_t>()])
        ctx.fail(name("bufferView", v), "reads buffer ", b->get<std::uint64_t>(),
                 ", which has no uri (only a GLB's buffer 0 may omit it, or a fallback buffer that ",
                 kMeshopt, " views decode into)");
    }
  }
  const json* meshes = member(root, "meshes");
  if (!meshes || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json* prims = member((*meshes)[m], "primitives");
    if (!prims || !prims->is_array()) continue;
    for (std::size_t p = 0; p < prims->size(); ++p)
      if (const json* ext = extension((*prims)[p], kDraco))
        facts->draco.push_back(draco_primitive(ctx, (*prims)[p], *ext, m, p, views, *facts));
  }
}

}  // namespace vsl::gltf
