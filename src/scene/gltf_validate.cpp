// Model validation: references, byte ranges, attribute types, the node
// hierarchy and numbers. tinygltf checks almost none of this, and nothing
// later reads a byte or follows an index that has not passed here.
#include <cfloat>
#include <climits>
#include <cmath>

#include "scene/gltf_internal.h"

namespace vsl::gltf {
namespace {

bool in_range(int i, std::size_t n) { return i >= 0 && std::size_t(i) < n; }

bool fits_float(double v) { return std::isfinite(v) && std::fabs(v) <= double(FLT_MAX); }

bool all_fit_float(const std::vector<double>& v) {
  for (double x : v)
    if (!fits_float(x)) return false;
  return true;
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "?";
  }
}

const char* component_name(int c) {
  switch (c) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    default: return "invalid";
  }
}

void check_buffer_views(const Ctx& ctx, const tinygltf::Model& m, const JsonFacts& facts) {
  for (std::size_t i = 0; i < m.bufferViews.size(); ++i) {
    const tinygltf::BufferView& v = m.bufferViews[i];
    const std::string obj = name("bufferView", i);
    if (!in_range(v.buffer, m.buffers.size()))
      ctx.fail(obj, "buffer ", v.buffer, " out of range (", m.buffers.size(), " buffers)");
    const std::uint64_t length = facts.buffer_lengths[std::size_t(v.buffer)];
    std::uint64_t end = 0;
    if (!add_ok(v.byteOffset, v.byteLength, &end))
      ctx.fail(obj, "byteOffset ", v.byteOffset, " + byteLength ", v.byteLength, " overflows");
    if (end > length)
      ctx.fail(obj, "range [", v.byteOffset, ", ", end, ") exceeds buffer ", v.buffer,
               " (length ", length, ")");
    if (v.byteLength < 1) ctx.fail(obj, "byteLength must be at least 1");
  }
}

void check_accessors(const Ctx& ctx, const tinygltf::Model& m) {
  for (std::size_t i = 0; i < m.accessors.size(); ++i) {
    const tinygltf::Accessor& a = m.accessors[i];
    const std::string obj = name("accessor", i);
    if (std::string(component_name(a.componentType)) == "invalid")
      ctx.fail(obj, "invalid componentType ", a.componentType);
    if (std::string(type_name(a.type)) == "?") ctx.fail(obj, "invalid type");
    if (a.bufferView < 0) continue;  // all zeros (or sparse); primitives refuse it
    if (!in_range(a.bufferView, m.bufferViews.size()))
      ctx.fail(obj, "bufferView ", a.bufferView, " out of range (", m.bufferViews.size(),
               " bufferViews)");
    const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
    const std::uint64_t elem = element_size(a);
    if (v.byteStride != 0 && v.byteStride < elem)
      ctx.fail(obj, "bufferView ", a.bufferView, " byteStride ", v.byteStride,
               " is smaller than the element size ", elem);
    if (a.count == 0) continue;
    const std::uint64_t stride = v.byteStride != 0 ? v.byteStride : elem;
    std::uint64_t span = 0, end = 0;
    if (!mul_ok(a.count - 1, stride, &span) || !add_ok(span, elem, &end) ||
        !add_ok(end, a.byteOffset, &end))
      ctx.fail(obj, "byteOffset ", a.byteOffset, " + count ", a.count, " x stride ", stride,
               " overflows");
    if (end > v.byteLength)
      ctx.fail(obj, "range [", a.byteOffset, ", ", end, ") exceeds bufferView ", a.bufferView,
               " (length ", v.byteLength, ")");
  }
}

void check_textures(const Ctx& ctx, const tinygltf::Model& m) {
  for (std::size_t i = 0; i < m.textures.size(); ++i) {
    const tinygltf::Texture& t = m.textures[i];
    if (t.source != -1 && !in_range(t.source, m.images.size()))
      ctx.fail(name("texture", i), "source ", t.source, " out of range (", m.images.size(), " images)");
    if (t.sampler != -1 && !in_range(t.sampler, m.samplers.size()))
      ctx.fail(name("texture", i), "sampler ", t.sampler, " out of range (", m.samplers.size(),
               " samplers)");
  }
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const tinygltf::Material& mat = m.materials[i];
    const std::pair<const char*, int> refs[] = {
        {"baseColorTexture", mat.pbrMetallicRoughness.baseColorTexture.index},
        {"metallicRoughnessTexture", mat.pbrMetallicRoughness.metallicRoughnessTexture.index},
        {"normalTexture", mat.normalTexture.index},
        {"occlusionTexture", mat.occlusionTexture.index},
        {"emissiveTexture", mat.emissiveTexture.index}};
    for (const auto& [what, index] : refs)
      if (index != -1 && !in_range(index, m.textures.size()))
        ctx.fail(name("material", i), what, " index ", index, " out of range (", m.textures.size(),
                 " textures)");
  }
}

// An accessor vsl reads: it must have bytes of its own.
void check_readable(const Ctx& ctx, const tinygltf::Model& m, int index, const std::string& use) {
  const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
  if (a.sparse.isSparse)
    ctx.fail(name("accessor", index), "sparse accessors are not supported (", use, ")");
  if (a.bufferView < 0) ctx.fail(name("accessor", index), "has no bufferView (", use, ")");
}

// Component types a vertex attribute may have: glTF 2.0's, widened by
// KHR_mesh_quantization when the file declares it.
struct Allowed {
  bool float_ = true, unorm8 = false, unorm16 = false, snorm8 = false, snorm16 = false;
  bool int8 = false, uint8 = false, int16 = false, uint16 = false;  // not normalized
  bool accepts(const tinygltf::Accessor& a) const {
    switch (a.componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: return float_;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return a.normalized ? unorm8 : uint8;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return a.normalized ? unorm16 : uint16;
      case TINYGLTF_COMPONENT_TYPE_BYTE: return a.normalized ? snorm8 : int8;
      case TINYGLTF_COMPONENT_TYPE_SHORT: return a.normalized ? snorm16 : int16;
      default: return false;
    }
  }
};

void check_attribute(const Ctx& ctx, const tinygltf::Model& m, int index, const std::string& attr,
                     const std::string& prim, bool quantized) {
  const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
  Allowed core, ext;  // ext: with KHR_mesh_quantization
  bool vec_ok = false;
  const char* want = "";
  const char* want_ext = "";
  if (attr == "POSITION") {
    vec_ok = a.type == TINYGLTF_TYPE_VEC3;
    ext = {true, true, true, true, true, true, true, true, true};
    want = "float VEC3";
    want_ext = "VEC3 of float or (normalized) byte/short";
  } else if (attr == "NORMAL" || attr == "TANGENT") {
    vec_ok = a.type == (attr == "NORMAL" ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4);
    ext.snorm8 = ext.snorm16 = true;
    want = attr == "NORMAL" ? "float VEC3" : "float VEC4";
    want_ext = attr == "NORMAL" ? "VEC3 of float or normalized byte/short" : "VEC4 of float or normalized byte/short";
  } else if (attr == "TEXCOORD_0" || attr == "TEXCOORD_1") {
    vec_ok = a.type == TINYGLTF_TYPE_VEC2;
    core.unorm8 = core.unorm16 = true;
    ext = {true, true, true, true, true, true, true, true, true};
    want = "VEC2 of float or normalized unsigned byte/short";
    want_ext = "VEC2 of float or (normalized) byte/short";
  } else if (attr == "COLOR_0") {
    vec_ok = a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4;
    core.unorm8 = core.unorm16 = true;
    ext = core;
    want = want_ext = "VEC3 or VEC4 of float or normalized unsigned byte/short";
  } else {
    return;  // not read
  }
  const Allowed& allowed = quantized ? ext : core;
  if (!vec_ok || !allowed.accepts(a)) {
    const bool ext_would = vec_ok && ext.accepts(a);
    ctx.fail(name("accessor", index), attr, " of ", prim, " must be ", quantized ? want_ext : want, " (got ",
             a.normalized ? "normalized " : "", component_name(a.componentType), " ", type_name(a.type), ")",
             ext_would && !quantized ? "; KHR_mesh_quantization allows it, but the file does not declare it" : "");
  }
  check_readable(ctx, m, index, attr + " of " + prim);
}

void check_meshes(const Ctx& ctx, const tinygltf::Model& m, bool quantized) {
  static const char* kModes[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP",
                                 "TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
  for (std::size_t mi = 0; mi < m.meshes.size(); ++mi) {
    for (std::size_t pi = 0; pi < m.meshes[mi].primitives.size(); ++pi) {
      const tinygltf::Primitive& p = m.meshes[mi].primitives[pi];
      const std::string prim = prim_name(mi, pi);
      if (p.mode != TINYGLTF_MODE_TRIANGLES)
        ctx.fail(prim, "mode ", p.mode, p.mode >= 0 && p.mode < 7 ? cat(" (", kModes[p.mode], ")") : "",
                 " is not supported (only TRIANGLES)");
      if (p.material != -1 && !in_range(p.material, m.materials.size()))
        ctx.fail(prim, "material ", p.material, " out of range (", m.materials.size(), " materials)");
      std::uint64_t count = 0;
      const std::string* first = nullptr;  // all attributes share one count
      for (const auto& [attr, index] : p.attributes) {
        if (!in_range(index, m.accessors.size()))
          ctx.fail(prim, "attribute ", attr, " accessor ", index, " out of range (",
                   m.accessors.size(), " accessors)");
        const std::uint64_t n = m.accessors[std::size_t(index)].count;
        if (!first) {
          first = &attr;
          count = n;
        } else if (n != count) {
          ctx.fail(prim, "attribute ", attr, " has ", n, " elements, ", *first, " has ", count);
        }
        check_attribute(ctx, m, index, attr, prim, quantized);
      }
      for (const auto& target : p.targets)
        for (const auto& [attr, index] : target)
          if (!in_range(index, m.accessors.size()))
            ctx.fail(prim, "morph target ", attr, " accessor ", index, " out of range");
      if (p.indices != -1) {
        if (!in_range(p.indices, m.accessors.size()))
          ctx.fail(prim, "indices accessor ", p.indices, " out of range (", m.accessors.size(),
                   " accessors)");
        const tinygltf::Accessor& a = m.accessors[std::size_t(p.indices)];
        const int c = a.componentType;
        if (a.type != TINYGLTF_TYPE_SCALAR ||
            (c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             c != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
          ctx.fail(name("accessor", p.indices), "indices of ", prim,
                   " must be unsigned byte/short/int SCALAR (got ", component_name(c), " ",
                   type_name(a.type), ")");
        check_readable(ctx, m, p.indices, "indices of " + prim);
      }
    }
  }
}

void check_transform(const Ctx& ctx, const tinygltf::Node& n, const std::string& obj) {
  const std::pair<const char*, const std::vector<double>*> parts[] = {
      {"matrix", &n.matrix}, {"translation", &n.translation}, {"rotation", &n.rotation}, {"scale", &n.scale}};
  const std::size_t sizes[] = {16, 3, 4, 3};
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& [what, v] = parts[i];
    if (!v->empty() && v->size() != sizes[i])
      ctx.fail(obj, what, " has ", v->size(), " numbers (expected ", sizes[i], ")");
    if (!all_fit_float(*v)) ctx.fail(obj, what, " holds a number that is not finite as a float");
  }
  if (n.rotation.size() == 4) {
    const double len2 = n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                        n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3];
    if (!(len2 > 1e-12) || !std::isfinite(len2)) ctx.fail(obj, "rotation quaternion has zero length");
  }
}

void check_nodes(const Ctx& ctx, const tinygltf::Model& m, std::vector<int>* parent) {
  const std::size_t n = m.nodes.size();
  parent->assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const tinygltf::Node& node = m.nodes[i];
    const std::string obj = name("node", i);
    if (node.mesh != -1 && !in_range(node.mesh, m.meshes.size()))
      ctx.fail(obj, "mesh ", node.mesh, " out of range (", m.meshes.size(), " meshes)");
    if (node.camera != -1 && !in_range(node.camera, m.cameras.size()))
      ctx.fail(obj, "camera ", node.camera, " out of range (", m.cameras.size(), " cameras)");
    if (node.skin != -1 && !in_range(node.skin, m.skins.size()))
      ctx.fail(obj, "skin ", node.skin, " out of range (", m.skins.size(), " skins)");
    const int light = node_light(node);
    if (light != -1 && !in_range(light, m.lights.size()))
      ctx.fail(obj, "KHR_lights_punctual light reference is invalid or out of range (",
               m.lights.size(), " lights)");
    check_transform(ctx, node, obj);
    for (int c : node.children) {
      if (!in_range(c, n)) ctx.fail(obj, "child ", c, " out of range (", n, " nodes)");
      if (std::size_t(c) == i) ctx.fail(obj, "is its own child (cycle)");
      if ((*parent)[std::size_t(c)] != -1)
        ctx.fail(name("node", c), "has two parents (node ", (*parent)[std::size_t(c)], " and node ", i, ")");
      (*parent)[std::size_t(c)] = int(i);
    }
  }
  // With at most one parent each, a cycle is a parent chain that comes back.
  std::vector<char> state(n, 0);  // 0 unseen, 1 on the current chain, 2 done
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> chain;
    int at = int(i);
    while (at != -1 && state[std::size_t(at)] == 0) {
      state[std::size_t(at)] = 1;
      chain.push_back(std::size_t(at));
      at = (*parent)[std::size_t(at)];
    }
    if (at != -1 && state[std::size_t(at)] == 1) ctx.fail(name("node", at), "is part of a cycle");
    for (std::size_t c : chain) state[c] = 2;
  }
}

void check_scenes(const Ctx& ctx, const tinygltf::Model& m, const std::vector<int>& parent) {
  if (m.defaultScene != -1 && !in_range(m.defaultScene, m.scenes.size()))
    ctx.fail("scene", "default scene ", m.defaultScene, " out of range (", m.scenes.size(), " scenes)");
  for (std::size_t s = 0; s < m.scenes.size(); ++s) {
    std::vector<char> listed(m.nodes.size(), 0);
    for (int r : m.scenes[s].nodes) {
      if (!in_range(r, m.nodes.size()))
        ctx.fail(name("scene", s), "node ", r, " out of range (", m.nodes.size(), " nodes)");
      if (parent[std::size_t(r)] != -1)
        ctx.fail(name("node", r), "is a root of scene ", s, " but a child of node ", parent[std::size_t(r)]);
      if (listed[std::size_t(r)]) ctx.fail(name("node", r), "is listed twice in scene ", s);
      listed[std::size_t(r)] = 1;
    }
  }
}

void check_cameras(const Ctx& ctx, const tinygltf::Model& m) {
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t i = 0; i < m.cameras.size(); ++i) {
    const tinygltf::Camera& c = m.cameras[i];
    const std::string obj = name("camera", i);
    if (c.type == "perspective") {
      const tinygltf::PerspectiveCamera& p = c.perspective;
      if (!fits_float(p.yfov) || !(p.yfov > 0.0 && p.yfov < kPi))
        ctx.fail(obj, "yfov ", p.yfov, " is outside (0, pi)");
      if (!fits_float(p.znear) || !(p.znear > 0.0)) ctx.fail(obj, "znear ", p.znear, " must be > 0");
      if (!fits_float(p.zfar) || (p.zfar != 0.0 && !(p.zfar > p.znear)))
        ctx.fail(obj, "zfar ", p.zfar, " must be greater than znear ", p.znear);
      if (!fits_float(p.aspectRatio) || p.aspectRatio < 0.0)
        ctx.fail(obj, "aspectRatio ", p.aspectRatio, " must be > 0");
    } else {  // orthographic: not rendered, but still checked
      const tinygltf::OrthographicCamera& o = c.orthographic;
      if (!fits_float(o.xmag) || !fits_float(o.ymag) || o.xmag == 0.0 || o.ymag == 0.0)
        ctx.fail(obj, "xmag/ymag must be finite and non-zero");
      if (!fits_float(o.znear) || !fits_float(o.zfar) || o.znear < 0.0 || !(o.zfar > o.znear))
        ctx.fail(obj, "needs 0 <= znear < zfar (got ", o.znear, ", ", o.zfar, ")");
    }
  }
}

void check_lights(const Ctx& ctx, const tinygltf::Model& m) {
  constexpr double kHalfPi = 1.57079632679489661923;
  for (std::size_t i = 0; i < m.lights.size(); ++i) {
    const tinygltf::Light& l = m.lights[i];
    const std::string obj = name("light", i);
    if (l.type != "point" && l.type != "spot" && l.type != "directional")
      ctx.fail(obj, "unknown type '", l.type, "'");
    if (!l.color.empty() && l.color.size() != 3) ctx.fail(obj, "color needs 3 numbers");
    for (double v : l.color)
      if (!fits_float(v) || v < 0.0) ctx.fail(obj, "color component ", v, " must be finite and >= 0");
    if (!fits_float(l.intensity) || l.intensity < 0.0)
      ctx.fail(obj, "intensity ", l.intensity, " must be finite and >= 0");
    if (!fits_float(l.range) || l.range < 0.0) ctx.fail(obj, "range ", l.range, " must be > 0");
    if (l.type == "spot") {
      const double in = l.spot.innerConeAngle, out = l.spot.outerConeAngle;
      if (!std::isfinite(in) || !std::isfinite(out) || in < 0.0 || in > out || !(out > 0.0) ||
          out > kHalfPi + 1e-9)
        ctx.fail(obj, "cone angles need 0 <= inner <= outer <= pi/2 (got ", in, ", ", out, ")");
    }
  }
}

}  // namespace

std::uint64_t element_size(const tinygltf::Accessor& a) {
  const int c = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  const int n = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
  if (c <= 0 || n <= 0) return 0;
  // Matrix columns start 4-byte aligned (glTF 2.0, data alignment).
  if (a.type == TINYGLTF_TYPE_MAT2 && c == 1) return 8;
  if (a.type == TINYGLTF_TYPE_MAT3 && c == 1) return 12;
  if (a.type == TINYGLTF_TYPE_MAT3 && c == 2) return 24;
  return std::uint64_t(c) * std::uint64_t(n);
}

int node_light(const tinygltf::Node& node) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end()) return -1;
  const tinygltf::Value& ext = it->second;
  if (!ext.IsObject() || !ext.Has("light")) return INT_MIN;
  const tinygltf::Value& v = ext.Get("light");
  if (!v.IsNumber()) return INT_MIN;
  const double d = v.GetNumberAsDouble();  // may arrive as int or real
  if (!(d >= 0.0 && d <= double(INT_MAX)) || d != std::floor(d)) return INT_MIN;
  return int(d);
}

void validate_model(const Ctx& ctx, const tinygltf::Model& model, const JsonFacts& facts) {
  check_buffer_views(ctx, model, facts);
  check_accessors(ctx, model);
  check_textures(ctx, model);
  check_meshes(ctx, model, facts.quantized);
  std::vector<int> parent;
  check_nodes(ctx, model, &parent);
  check_scenes(ctx, model, parent);
  check_cameras(ctx, model);
  check_lights(ctx, model);
}

}  // namespace vsl::gltf
