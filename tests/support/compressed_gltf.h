// One small scene (a vertex-coloured sphere on a textured floor, a point
// light, a camera) written as GLB in each geometry encoding the loader reads:
// plain floats, KHR_mesh_quantization, EXT_meshopt_compression (over the
// quantized layout with octahedral and exponential filters, and over plain
// floats) and KHR_draco_mesh_compression (lossless and quantized). The
// encoders are the libraries' own (Draco, meshoptimizer), so that the loader's
// decoding is checked against an independent writer (Draco's through
// src/draco, which only wraps the library).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "core/image.h"
#include "draco/draco_codec.h"

namespace vsl::test {

enum class Encoding { Plain, Quantized, MeshoptQuantized, MeshoptFloat, DracoLossless, DracoQuantized };

inline const char* encoding_name(Encoding e) {
  switch (e) {
    case Encoding::Plain: return "plain";
    case Encoding::Quantized: return "quantized";
    case Encoding::MeshoptQuantized: return "meshopt_quantized";
    case Encoding::MeshoptFloat: return "meshopt_float";
    case Encoding::DracoLossless: return "draco_lossless";
    case Encoding::DracoQuantized: return "draco_quantized";
  }
  return "?";
}

struct TestMesh {
  std::vector<glm::vec3> pos, normal;
  std::vector<glm::vec2> uv;
  std::vector<glm::vec4> color, tangent;  // empty: none
  std::vector<std::uint32_t> idx;
};

// A unit-diameter sphere centred at the origin, seams and poles duplicated.
inline TestMesh test_sphere(int nu = 32, int nv = 16) {
  TestMesh m;
  const float pi = 3.14159265f;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const float u = float(i) / float(nu), v = float(j) / float(nv);
      const glm::vec3 n(std::sin(v * pi) * std::cos(2 * pi * u), std::cos(v * pi), -std::sin(v * pi) * std::sin(2 * pi * u));
      m.pos.push_back(0.5f * n);
      m.normal.push_back(n);
      m.uv.emplace_back(u, v);
      m.color.emplace_back(0.5f + 0.5f * n.x, 0.6f + 0.3f * n.y, 0.5f - 0.4f * n.z, 1.0f);
    }
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const std::uint32_t a = std::uint32_t(j * (nu + 1) + i), b = a + 1, c = a + std::uint32_t(nu + 1), d = c + 1;
      for (std::uint32_t k : {a, c, b, b, c, d}) m.idx.push_back(k);
    }
  return m;
}

// A 3 x 3 floor at y = 0 with a tangent frame.
inline TestMesh test_floor() {
  TestMesh m;
  for (int k = 0; k < 4; ++k) {
    const float x = (k & 1) ? 1.5f : -1.5f, z = (k & 2) ? 1.5f : -1.5f;
    m.pos.emplace_back(x, 0.0f, z);
    m.normal.emplace_back(0.0f, 1.0f, 0.0f);
    m.uv.emplace_back((k & 1) ? 1.0f : 0.0f, (k & 2) ? 1.0f : 0.0f);
    m.tangent.emplace_back(1.0f, 0.0f, 0.0f, 1.0f);
  }
  m.idx = {0, 2, 1, 1, 2, 3};
  return m;
}

// Builds the JSON and the BIN chunk of one GLB.
class GlbWriter {
 public:
  nlohmann::json doc = {{"asset", {{"version", "2.0"}, {"generator", "vsl tests"}}}};
  std::vector<unsigned char> bin;

  // Appends bytes to the BIN chunk, 4-aligned; returns their offset.
  std::size_t append(const std::vector<unsigned char>& bytes) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t at = bin.size();
    bin.insert(bin.end(), bytes.begin(), bytes.end());
    return at;
  }
  int add(const char* key, nlohmann::json obj) {
    doc[key].push_back(std::move(obj));
    return int(doc[key].size() - 1);
  }
  int view(const std::vector<unsigned char>& bytes, int stride = 0) {
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", append(bytes)}, {"byteLength", bytes.size()}};
    if (stride) v["byteStride"] = stride;
    return add("bufferViews", v);
  }
  int accessor(int view, int component, std::size_t count, const char* type, bool normalized = false) {
    nlohmann::json a = {{"componentType", component}, {"count", count}, {"type", type}};
    if (view >= 0) a["bufferView"] = view;
    if (normalized) a["normalized"] = true;
    return add("accessors", a);
  }
  std::vector<unsigned char> glb() const {
    std::string j = doc.dump();
    while (j.size() % 4) j += ' ';
    std::vector<unsigned char> b = bin;
    while (b.size() % 4) b.push_back(0);
    if (b.empty()) b.assign(4, 0);
    std::vector<unsigned char> out;
    auto put = [&](std::uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    put(0x46546C67);
    put(2);
    put(std::uint32_t(28 + j.size() + b.size()));
    put(std::uint32_t(j.size()));
    put(0x4E4F534A);
    out.insert(out.end(), j.begin(), j.end());
    put(std::uint32_t(b.size()));
    put(0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
    return out;
  }
};

// count elements of stride bytes; fill(i, p) writes element i at p.
template <class F>
std::vector<unsigned char> pack(std::size_t count, std::size_t stride, F fill) {
  std::vector<unsigned char> out(count * stride, 0);
  for (std::size_t i = 0; i < count; ++i) fill(i, out.data() + i * stride);
  return out;
}

template <class T>
void put(unsigned char* p, int j, T v) {
  std::memcpy(p + std::size_t(j) * sizeof(T), &v, sizeof(T));
}

template <class T>
T quantize(float x, float scale) {
  return T(std::lround(x * scale));
}

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125, kFloat = 5126;

// The attribute streams of one mesh in a chosen layout, before compression.
struct Stream {
  const char* attribute;  // glTF semantic, or "indices"
  std::vector<unsigned char> bytes;
  int stride, component;
  std::size_t count;
  const char* type;
  bool normalized;
  const char* filter;  // meshopt filter for this stream ("NONE" unless set)
};

// Plain floats, 32-bit indices.
inline std::vector<Stream> float_streams(const TestMesh& m) {
  const std::size_t n = m.pos.size();
  std::vector<Stream> s;
  s.push_back({"POSITION", pack(n, 12, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, m.pos[i][j]); }), 12, kFloat, n, "VEC3", false, "NONE"});
  s.push_back({"NORMAL", pack(n, 12, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, m.normal[i][j]); }), 12, kFloat, n, "VEC3", false, "NONE"});
  s.push_back({"TEXCOORD_0", pack(n, 8, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 2; ++j) put(p, j, m.uv[i][j]); }), 8, kFloat, n, "VEC2", false, "NONE"});
  if (!m.color.empty())
    s.push_back({"COLOR_0", pack(n, 16, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 4; ++j) put(p, j, m.color[i][j]); }), 16, kFloat, n, "VEC4", false, "NONE"});
  if (!m.tangent.empty())
    s.push_back({"TANGENT", pack(n, 16, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 4; ++j) put(p, j, m.tangent[i][j]); }), 16, kFloat, n, "VEC4", false, "NONE"});
  s.push_back({"indices", pack(m.idx.size(), 4, [&](std::size_t i, unsigned char* p) { put(p, 0, m.idx[i]); }), 4, kUInt, m.idx.size(), "SCALAR", false, "NONE"});
  return s;
}

// KHR_mesh_quantization as gltfpack lays it out. The sphere: unsigned short
// positions in [0, 65535] (the node scales them back), byte normals, unsigned
// short UVs, unsigned byte colours. The floor: signed normalized short
// positions, short normals, byte tangents, unnormalized byte UVs. With
// meshopt, the sphere's normals go through the octahedral filter and its UVs
// stay floats for the exponential filter.
inline std::vector<Stream> quantized_streams(const TestMesh& m, bool sphere, bool meshopt) {
  const std::size_t n = m.pos.size();
  std::vector<Stream> s;
  if (sphere) {
    s.push_back({"POSITION", pack(n, 8, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, quantize<std::uint16_t>(m.pos[i][j] + 0.5f, 65535.0f)); }), 8, kUShort, n, "VEC3", false, "NONE"});
    if (meshopt) {
      std::vector<float> in(n * 4, 0.0f);
      for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) in[i * 4 + std::size_t(j)] = m.normal[i][j];
      std::vector<unsigned char> out(n * 4);
      meshopt_encodeFilterOct(out.data(), n, 4, 8, in.data());
      s.push_back({"NORMAL", out, 4, kByte, n, "VEC3", true, "OCTAHEDRAL"});
      std::vector<float> uv(n * 2);
      for (std::size_t i = 0; i < n; ++i) uv[i * 2] = m.uv[i].x, uv[i * 2 + 1] = m.uv[i].y;
      std::vector<unsigned char> ue(n * 8);
      meshopt_encodeFilterExp(ue.data(), n, 8, 15, uv.data());
      s.push_back({"TEXCOORD_0", ue, 8, kFloat, n, "VEC2", false, "EXPONENTIAL"});
    } else {
      s.push_back({"NORMAL", pack(n, 4, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, quantize<std::int8_t>(m.normal[i][j], 127.0f)); }), 4, kByte, n, "VEC3", true, "NONE"});
      s.push_back({"TEXCOORD_0", pack(n, 4, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 2; ++j) put(p, j, quantize<std::uint16_t>(m.uv[i][j], 65535.0f)); }), 4, kUShort, n, "VEC2", true, "NONE"});
    }
    s.push_back({"COLOR_0", pack(n, 4, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 4; ++j) put(p, j, quantize<std::uint8_t>(m.color[i][j], 255.0f)); }), 4, kUByte, n, "VEC4", true, "NONE"});
    s.push_back({"indices", pack(m.idx.size(), 2, [&](std::size_t i, unsigned char* p) { put(p, 0, std::uint16_t(m.idx[i])); }), 2, kUShort, m.idx.size(), "SCALAR", false, "NONE"});
  } else {
    s.push_back({"POSITION", pack(n, 8, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, quantize<std::int16_t>(m.pos[i][j] / 1.5f, 32767.0f)); }), 8, kShort, n, "VEC3", true, "NONE"});
    s.push_back({"NORMAL", pack(n, 8, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 3; ++j) put(p, j, quantize<std::int16_t>(m.normal[i][j], 32767.0f)); }), 8, kShort, n, "VEC3", true, "NONE"});
    s.push_back({"TANGENT", pack(n, 4, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 4; ++j) put(p, j, quantize<std::int8_t>(m.tangent[i][j], 127.0f)); }), 4, kByte, n, "VEC4", true, "NONE"});
    s.push_back({"TEXCOORD_0", pack(n, 4, [&](std::size_t i, unsigned char* p) { for (int j = 0; j < 2; ++j) put(p, j, quantize<std::int8_t>(m.uv[i][j], 1.0f)); }), 4, kByte, n, "VEC2", false, "NONE"});
    // meshopt's INDICES mode takes 2- or 4-byte indices only.
    if (meshopt)
      s.push_back({"indices", pack(m.idx.size(), 2, [&](std::size_t i, unsigned char* p) { put(p, 0, std::uint16_t(m.idx[i])); }), 2, kUShort, m.idx.size(), "SCALAR", false, "NONE"});
    else
      s.push_back({"indices", pack(m.idx.size(), 1, [&](std::size_t i, unsigned char* p) { p[0] = std::uint8_t(m.idx[i]); }), 1, kUByte, m.idx.size(), "SCALAR", false, "NONE"});
  }
  return s;
}

// Writes streams as plain bufferViews, or meshopt-compressed ones decoding
// into buffer 1 (a placeholder with no bytes, or zeros that a loader ignoring
// the extension would show). Returns the primitive's attributes and indices.
inline nlohmann::json write_streams(GlbWriter* w, const std::vector<Stream>& streams, bool meshopt,
                                    bool triangles, std::size_t* fallback_bytes) {
  nlohmann::json prim = {{"attributes", nlohmann::json::object()}};
  for (const Stream& s : streams) {
    const bool indices = std::string(s.attribute) == "indices";
    int view;
    if (!meshopt) {
      view = w->view(s.bytes, indices ? 0 : s.stride);
    } else {
      std::vector<unsigned char> enc;
      const char* mode;
      if (!indices) {
        enc.resize(meshopt_encodeVertexBufferBound(s.count, std::size_t(s.stride)));
        enc.resize(meshopt_encodeVertexBuffer(enc.data(), enc.size(), s.bytes.data(), s.count, std::size_t(s.stride)));
        mode = "ATTRIBUTES";
      } else {
        std::vector<unsigned> idx(s.count);
        for (std::size_t i = 0; i < s.count; ++i) {
          std::uint32_t v = 0;
          std::memcpy(&v, s.bytes.data() + i * std::size_t(s.stride), std::size_t(s.stride));
          idx[i] = v;
        }
        if (triangles) {
          enc.resize(meshopt_encodeIndexBufferBound(s.count, s.count));
          enc.resize(meshopt_encodeIndexBuffer(enc.data(), enc.size(), idx.data(), s.count));
          mode = "TRIANGLES";
        } else {
          enc.resize(meshopt_encodeIndexSequenceBound(s.count, s.count));
          enc.resize(meshopt_encodeIndexSequence(enc.data(), enc.size(), idx.data(), s.count));
          mode = "INDICES";
        }
      }
      while (*fallback_bytes % 4) ++*fallback_bytes;
      nlohmann::json ext = {{"buffer", 0}, {"byteOffset", w->append(enc)}, {"byteLength", enc.size()},
                            {"byteStride", s.stride}, {"count", s.count}, {"mode", mode}};
      if (std::string(s.filter) != "NONE") ext["filter"] = s.filter;
      nlohmann::json v = {{"buffer", 1}, {"byteOffset", *fallback_bytes}, {"byteLength", s.bytes.size()},
                          {"extensions", {{"EXT_meshopt_compression", ext}}}};
      if (!indices) v["byteStride"] = s.stride;
      view = w->add("bufferViews", v);
      *fallback_bytes += s.bytes.size();
    }
    const int acc = w->accessor(view, s.component, s.count, s.type, s.normalized);
    if (indices) prim["indices"] = acc;
    else prim["attributes"][s.attribute] = acc;
  }
  return prim;
}

// A Draco-compressed primitive; accessor counts follow the decoded mesh
// (Draco may merge points whose values are all equal).
inline nlohmann::json write_draco(GlbWriter* w, const TestMesh& m, bool quantized) {
  using K = draco_codec::EncodeAttribute::Kind;
  std::vector<draco_codec::EncodeAttribute> attrs;
  std::vector<const char*> semantic;
  auto add = [&](const char* name, K kind, int comps, bool bytes, int bits, auto get) {
    draco_codec::EncodeAttribute a;
    a.kind = kind;
    a.components = comps;
    a.as_bytes = bytes;
    a.bits = quantized ? bits : 0;
    for (std::size_t i = 0; i < m.pos.size(); ++i)
      for (int j = 0; j < comps; ++j) a.values.push_back(get(i)[j]);
    attrs.push_back(std::move(a));
    semantic.push_back(name);
  };
  add("POSITION", K::Position, 3, false, 14, [&](std::size_t i) { return m.pos[i]; });
  add("NORMAL", K::Normal, 3, false, 10, [&](std::size_t i) { return m.normal[i]; });
  add("TEXCOORD_0", K::TexCoord, 2, false, 12, [&](std::size_t i) { return m.uv[i]; });
  if (!m.color.empty()) add("COLOR_0", K::Color, 4, true, 0, [&](std::size_t i) { return m.color[i]; });
  if (!m.tangent.empty()) add("TANGENT", K::Generic, 4, false, 10, [&](std::size_t i) { return m.tangent[i]; });
  std::vector<unsigned char> bytes;
  std::string why = draco_codec::encode(m.pos.size(), m.idx, &attrs, &bytes);
  if (!why.empty()) throw std::runtime_error("draco encode: " + why);
  draco_codec::Mesh decoded;
  std::vector<draco_codec::Attribute> none;
  why = draco_codec::decode(bytes.data(), bytes.size(), std::size_t(1) << 20, std::size_t(1) << 20, &decoded, &none);
  if (!why.empty()) throw std::runtime_error("draco decode: " + why);

  nlohmann::json prim = {{"attributes", nlohmann::json::object()}};
  nlohmann::json ids = nlohmann::json::object();
  for (std::size_t k = 0; k < attrs.size(); ++k) {
    const int comps = attrs[k].components;
    nlohmann::json a = {{"componentType", attrs[k].as_bytes ? kUByte : kFloat}, {"count", decoded.points},
                        {"type", comps == 2 ? "VEC2" : comps == 3 ? "VEC3" : "VEC4"}};
    if (attrs[k].as_bytes) a["normalized"] = true;
    prim["attributes"][semantic[k]] = w->add("accessors", a);
    ids[semantic[k]] = attrs[k].id;
  }
  prim["indices"] = w->add("accessors", {{"componentType", kUInt}, {"count", decoded.indices.size()}, {"type", "SCALAR"}});
  prim["extensions"] = {{"KHR_draco_mesh_compression", {{"bufferView", w->view(bytes)}, {"attributes", ids}}}};
  return prim;
}

// A node whose -Z looks from eye at target.
inline nlohmann::json look_at_node(glm::vec3 eye, glm::vec3 target) {
  const glm::quat q = glm::quatLookAtRH(glm::normalize(target - eye), glm::vec3(0, 1, 0));
  return {{"translation", {eye.x, eye.y, eye.z}}, {"rotation", {q.x, q.y, q.z, q.w}}};
}

// Writes the scene in an encoding (and the floor's texture beside it,
// unless textured is false); returns the GLB's path.
inline std::string write_compressed_scene(const std::filesystem::path& dir, Encoding e, bool textured = true) {
  std::filesystem::create_directories(dir);
  if (textured) {
    std::vector<std::uint8_t> checker;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 3; ++c) checker.push_back(((x + y) & 1) ? std::uint8_t(200 - 40 * c) : std::uint8_t(60 + 30 * c));
    write_png_rgb8((dir / "checker.png").string(), 8, 8, checker);
  }

  GlbWriter w;
  const TestMesh sphere = test_sphere(), floor = test_floor();
  const bool quantized = e == Encoding::Quantized || e == Encoding::MeshoptQuantized;
  const bool meshopt = e == Encoding::MeshoptQuantized || e == Encoding::MeshoptFloat;
  const bool draco = e == Encoding::DracoLossless || e == Encoding::DracoQuantized;
  std::size_t fallback = 0;
  nlohmann::json prims[2];
  const TestMesh* meshes[2] = {&sphere, &floor};
  for (int k = 0; k < 2; ++k) {
    if (draco) prims[k] = write_draco(&w, *meshes[k], e == Encoding::DracoQuantized);
    else prims[k] = write_streams(&w, quantized ? quantized_streams(*meshes[k], k == 0, meshopt) : float_streams(*meshes[k]),
                                  meshopt, k == 0, &fallback);
    prims[k]["material"] = k;
  }
  w.doc["buffers"] = {{{"byteLength", 0}}};  // set below
  if (meshopt) {
    nlohmann::json fb = {{"byteLength", fallback}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}};
    if (e == Encoding::MeshoptFloat) {  // zeros a loader that ignores the extension would read
      std::string zeros((fallback + 2) / 3 * 4, 'A');
      for (std::size_t i = 0; i < (3 - fallback % 3) % 3; ++i) zeros[zeros.size() - 1 - i] = '=';
      fb["uri"] = "data:application/octet-stream;base64," + zeros;
    }
    w.doc["buffers"].push_back(fb);
  }
  w.doc["meshes"] = {{{"primitives", {prims[0]}}}, {{"primitives", {prims[1]}}}};
  w.doc["materials"] = {
      {{"name", "sphere"}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.45}}}},
      {{"name", "floor"}, {"pbrMetallicRoughness", {{"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}}};
  if (textured) {
    w.doc["images"] = {{{"uri", "checker.png"}}};
    w.doc["samplers"] = {{{"magFilter", 9728}, {"minFilter", 9728}}};
    w.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
    w.doc["materials"][1]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  }
  // The sphere's node undoes the unsigned short quantization: p = q / 65535 - 0.5.
  // The sphere sits on the floor: world = p + (0, 0.5, 0) = q / 65535 + (-0.5, 0, -0.5).
  nlohmann::json sphere_node = {{"mesh", 0}, {"translation", {0.0, 0.5, 0.0}}};
  if (quantized) {
    const double s = 1.0 / 65535.0;
    sphere_node["translation"] = {-0.5, 0.0, -0.5};
    sphere_node["scale"] = {s, s, s};
  }
  nlohmann::json floor_node = {{"mesh", 1}};
  if (quantized) floor_node["scale"] = {1.5, 1.5, 1.5};
  nlohmann::json camera_node = look_at_node({0.3f, 1.4f, 2.6f}, {0.0f, 0.35f, 0.0f});
  camera_node["camera"] = 0;
  nlohmann::json light_node = {{"translation", {0.9, 2.2, 0.7}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}};
  w.doc["nodes"] = {sphere_node, floor_node, camera_node, light_node};
  w.doc["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
  w.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.75}, {"znear", 0.05}}}}};
  w.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}, {"intensity", 12.0}}}}}}};
  nlohmann::json used = {"KHR_lights_punctual"};
  if (quantized) used.push_back("KHR_mesh_quantization");
  if (meshopt) used.push_back("EXT_meshopt_compression");
  if (draco) used.push_back("KHR_draco_mesh_compression");
  w.doc["extensionsUsed"] = used;
  nlohmann::json required = used;
  required.erase(0);
  if (!required.empty()) w.doc["extensionsRequired"] = required;
  while (w.bin.size() % 4) w.bin.push_back(0);
  w.doc["buffers"][0]["byteLength"] = std::max<std::size_t>(w.bin.size(), 4);
  if (w.bin.empty()) w.bin.assign(4, 0);

  const std::string path = (dir / (std::string(encoding_name(e)) + ".glb")).string();
  const std::vector<unsigned char> bytes = w.glb();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

}  // namespace vsl::test
