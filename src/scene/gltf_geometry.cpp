// Primitive geometry: reading validated accessors, flattening to world space,
// flat normals where the file has none, and tangents.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "scene/gltf_internal.h"

namespace vsl::gltf {
namespace {

// Where an accessor's elements lie; validate_model checked the whole range.
struct View {
  const unsigned char* base;
  std::size_t stride;
  std::size_t count;
  int component;
  bool normalized;
};

View view(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
  const tinygltf::BufferView& v = m.bufferViews[std::size_t(a.bufferView)];
  const tinygltf::Buffer& b = m.buffers[std::size_t(v.buffer)];
  const std::size_t stride = v.byteStride != 0 ? v.byteStride : std::size_t(element_size(a));
  return {b.data.data() + v.byteOffset + a.byteOffset, stride, a.count, a.componentType, a.normalized};
}

// Component j of element i, as float (unaligned-safe).
float component(const View& v, std::size_t i, int j) {
  const unsigned char* p = v.base + i * v.stride;
  switch (v.component) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return v.normalized ? float(p[j]) / 255.0f : float(p[j]);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t u;
      std::memcpy(&u, p + 2 * j, 2);
      return v.normalized ? float(u) / 65535.0f : float(u);
    }
    // Signed ones come with KHR_mesh_quantization; glTF's decoding is max(c / 127, -1).
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float c = float(static_cast<signed char>(p[j]));
      return v.normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t s;
      std::memcpy(&s, p + 2 * j, 2);
      return v.normalized ? std::max(float(s) / 32767.0f, -1.0f) : float(s);
    }
    default: {
      float f;
      std::memcpy(&f, p + 4 * j, 4);
      return f;
    }
  }
}

template <int N>
std::vector<glm::vec<N, float>> read_floats(const Ctx& ctx, const tinygltf::Model& m, int index,
                                            const char* what) {
  const View v = view(m, index);
  std::vector<glm::vec<N, float>> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    for (int j = 0; j < N; ++j) {
      const float f = component(v, i, j);
      if (!std::isfinite(f))
        ctx.fail(name("accessor", index), "non-finite ", what, " in element ", i);
      out[i][j] = f;
    }
  }
  return out;
}

std::vector<std::uint32_t> read_indices(const tinygltf::Model& m, int index) {
  const View v = view(m, index);
  std::vector<std::uint32_t> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    const unsigned char* p = v.base + i * v.stride;
    if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
      out[i] = p[0];
    } else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      out[i] = u;
    } else {
      std::memcpy(&out[i], p, 4);
    }
  }
  return out;
}

glm::vec3 safe_normalize(const glm::vec3& v, const glm::vec3& fallback) {
  const float len = glm::length(v);
  if (!(len > 1e-20f) || !std::isfinite(len)) return fallback;
  const glm::vec3 n = v / len;
  return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) ? n : fallback;
}

// Some unit vector orthogonal to unit n (Duff et al. 2017, branchless basis).
glm::vec3 any_orthogonal(const glm::vec3& n) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  return safe_normalize(glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x),
                        glm::vec3(1.0f, 0.0f, 0.0f));
}

// t made orthogonal to n and unit, or any orthogonal unit vector if t is degenerate.
glm::vec3 orthonormal_tangent(const glm::vec3& n, const glm::vec3& t) {
  const glm::vec3 o = t - n * glm::dot(n, t);
  const float len = glm::length(o);
  if (!(len > 1e-6f * std::max(glm::length(t), 1e-30f)) || !std::isfinite(len)) return any_orthogonal(n);
  return o / len;
}

// Per-vertex tangents from UVs (Lengyel 2001): accumulate each triangle's
// dP/du and dP/dv, then orthonormalise against the normal.
void generate_tangents(std::vector<Vertex>* verts, const std::vector<std::uint32_t>& idx, bool has_uv) {
  std::vector<glm::vec3> sdir(verts->size(), glm::vec3(0.0f)), tdir(verts->size(), glm::vec3(0.0f));
  if (has_uv) {
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      const Vertex& a = (*verts)[idx[t]];
      const Vertex& b = (*verts)[idx[t + 1]];
      const Vertex& c = (*verts)[idx[t + 2]];
      const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
      const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
      const float r = d1.x * d2.y - d2.x * d1.y;
      if (!(std::fabs(r) > 1e-20f)) continue;  // degenerate UVs contribute nothing
      const glm::vec3 s = (e1 * d2.y - e2 * d1.y) / r;
      const glm::vec3 u = (e2 * d1.x - e1 * d2.x) / r;
      if (!std::isfinite(s.x + s.y + s.z + u.x + u.y + u.z)) continue;
      for (int k = 0; k < 3; ++k) {
        sdir[idx[t + k]] += s;
        tdir[idx[t + k]] += u;
      }
    }
  }
  for (std::size_t i = 0; i < verts->size(); ++i) {
    Vertex& v = (*verts)[i];
    const glm::vec3 t = orthonormal_tangent(v.normal, sdir[i]);
    const float w = glm::dot(glm::cross(v.normal, t), tdir[i]) < 0.0f ? -1.0f : 1.0f;
    v.tangent = glm::vec4(t, w);
  }
}

}  // namespace

bool read_primitive(const Ctx& ctx, const tinygltf::Model& m, int mesh, int prim, LocalPrimitive* out) {
  const tinygltf::Primitive& p = m.meshes[std::size_t(mesh)].primitives[std::size_t(prim)];
  auto attr = [&](const char* key) {
    const auto it = p.attributes.find(key);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const int pos = attr("POSITION");
  if (pos < 0) return false;
  *out = LocalPrimitive{};
  out->positions = read_floats<3>(ctx, m, pos, "POSITION");
  const std::size_t n = out->positions.size();
  if (attr("NORMAL") >= 0) out->normals = read_floats<3>(ctx, m, attr("NORMAL"), "NORMAL");
  if (attr("TEXCOORD_0") >= 0) out->uvs = read_floats<2>(ctx, m, attr("TEXCOORD_0"), "TEXCOORD_0");
  if (attr("TEXCOORD_1") >= 0) out->uvs1 = read_floats<2>(ctx, m, attr("TEXCOORD_1"), "TEXCOORD_1");
  if (attr("COLOR_0") >= 0) {
    const int c = attr("COLOR_0");
    if (m.accessors[std::size_t(c)].type == TINYGLTF_TYPE_VEC4) {
      out->colors = read_floats<4>(ctx, m, c, "COLOR_0");
    } else {
      for (const glm::vec3& v : read_floats<3>(ctx, m, c, "COLOR_0")) out->colors.emplace_back(v, 1.0f);
    }
  }
  // Without normals the spec says: flat normals, and ignore the tangents.
  if (attr("TANGENT") >= 0 && !out->normals.empty())
    out->tangents = read_floats<4>(ctx, m, attr("TANGENT"), "TANGENT");

  const std::string where = prim_name(std::size_t(mesh), std::size_t(prim));
  if (p.indices >= 0) {
    out->indices = read_indices(m, p.indices);
    for (std::size_t i = 0; i < out->indices.size(); ++i)
      if (out->indices[i] >= n)
        ctx.fail(where, "index ", out->indices[i], " (element ", i, " of accessor ", p.indices,
                 ") out of range (", n, " vertices)");
  } else {
    if (n > kMaxIndices) ctx.fail(where, n, " vertices exceed the limit of ", kMaxIndices);
    out->indices.resize(n);
    for (std::size_t i = 0; i < n; ++i) out->indices[i] = std::uint32_t(i);
  }
  if (out->indices.size() % 3 != 0)
    ctx.fail(where, out->indices.size(), " indices is not a multiple of 3");
  return true;
}

void append_primitive(const Ctx& ctx, const LocalPrimitive& prim, const glm::dmat4& world,
                      int material, Scene* scene) {
  const glm::mat4 M(world);
  const glm::mat3 M3(M);
  const float det = glm::determinant(M3);
  // Cofactor matrix = det * inverse-transpose: defined even for singular M,
  // and with the sign of det it maps normals the right way round.
  const glm::mat3 cof = glm::mat3(glm::cross(M3[1], M3[2]), glm::cross(M3[2], M3[0]),
                                  glm::cross(M3[0], M3[1])) * (det < 0.0f ? -1.0f : 1.0f);
  const bool flip = det < 0.0f;  // a mirror turns CCW into CW
  const bool flat = prim.normals.empty();

  const std::size_t count = flat ? prim.indices.size() : prim.positions.size();
  if (scene->vertices.size() + count > kMaxVertices || scene->indices.size() + prim.indices.size() > kMaxIndices)
    ctx.fail("scene", "more than ", kMaxVertices, " vertices or ", kMaxIndices, " indices");

  std::vector<Vertex> verts;
  std::vector<std::uint32_t> idx(prim.indices);
  if (flip)
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);

  auto make = [&](std::uint32_t i) {
    Vertex v;
    v.position = glm::vec3(M * glm::vec4(prim.positions[i], 1.0f));
    if (!std::isfinite(v.position.x + v.position.y + v.position.z))
      ctx.fail("scene", "a world-space position overflows float");
    if (!prim.uvs.empty()) v.uv = prim.uvs[i];
    if (!prim.uvs1.empty()) v.uv1 = prim.uvs1[i];
    if (!prim.colors.empty()) v.color = glm::clamp(prim.colors[i], 0.0f, 1.0f);
    if (!flat) v.normal = safe_normalize(cof * prim.normals[i], glm::vec3(0.0f, 0.0f, 1.0f));
    return v;
  };
  if (flat) {
    // One vertex per corner so each triangle gets its own face normal.
    verts.reserve(idx.size());
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      const Vertex a = make(idx[t]), b = make(idx[t + 1]), c = make(idx[t + 2]);
      const glm::vec3 n = safe_normalize(glm::cross(b.position - a.position, c.position - a.position),
                                         glm::vec3(0.0f, 0.0f, 1.0f));
      for (Vertex v : {a, b, c}) {
        v.normal = n;
        verts.push_back(v);
      }
    }
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = std::uint32_t(i);
  } else {
    verts.reserve(prim.positions.size());
    std::vector<std::uint32_t> unnormalled;  // vertices whose given normal is zero
    for (std::size_t i = 0; i < prim.positions.size(); ++i) {
      verts.push_back(make(std::uint32_t(i)));
      const float len = glm::length(cof * prim.normals[i]);
      if (!(len > 1e-20f) || !std::isfinite(len)) unnormalled.push_back(std::uint32_t(i));
    }
    // They take the area-weighted normal of their triangles (front side,
    // counter-clockwise), as if the file had none; +Z only if those have no area.
    if (!unnormalled.empty()) {
      std::vector<glm::vec3> sum(verts.size(), glm::vec3(0.0f));
      for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::vec3 &a = verts[idx[t]].position, &b = verts[idx[t + 1]].position, &c = verts[idx[t + 2]].position;
        const glm::vec3 n = glm::cross(b - a, c - a);
        for (int k = 0; k < 3; ++k) sum[idx[t + std::size_t(k)]] += n;
      }
      for (std::uint32_t i : unnormalled) verts[i].normal = safe_normalize(sum[i], glm::vec3(0.0f, 0.0f, 1.0f));
    }
  }

  if (!prim.tangents.empty()) {
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const glm::vec4 t = prim.tangents[i];
      const glm::vec3 tw = orthonormal_tangent(verts[i].normal, M3 * glm::vec3(t));
      verts[i].tangent = glm::vec4(tw, (t.w < 0.0f) != flip ? -1.0f : 1.0f);
    }
  } else {
    generate_tangents(&verts, idx, !prim.uvs.empty());
  }

  const std::uint32_t base = std::uint32_t(scene->vertices.size());
  Primitive out;
  out.first_index = std::uint32_t(scene->indices.size());
  out.index_count = std::uint32_t(idx.size());
  out.material = material;
  scene->vertices.insert(scene->vertices.end(), verts.begin(), verts.end());
  for (std::uint32_t i : idx) scene->indices.push_back(base + i);
  if (out.index_count > 0) scene->primitives.push_back(out);
}

}  // namespace vsl::gltf
