// Helpers for the glTF loader tests: paths, temp files, GLB assembly and
// catching the loader's error message.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/gltf_loader.h"

namespace vsl::gltf_test {

using Bytes = std::vector<unsigned char>;

inline std::string data_path(const std::string& rel) { return std::string(VSL_TEST_DATA) + "/" + rel; }

// A per-process scratch directory for files the tests generate, removed at exit.
inline std::filesystem::path temp_dir() {
  struct Dir {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("vsl_gltf_test_" + std::to_string(::getpid()));
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  std::filesystem::create_directories(dir.path);
  return dir.path;
}

inline std::string write_temp(const std::string& name, const Bytes& bytes) {
  const std::string path = (temp_dir() / name).string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              std::streamsize(bytes.size()));
  return path;
}

inline Bytes read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void put32(Bytes* b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b->push_back(static_cast<unsigned char>(v >> (8 * i)));
}
inline void set32(Bytes* b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*b)[at + std::size_t(i)] = static_cast<unsigned char>(v >> (8 * i));
}

constexpr std::uint32_t kJson = 0x4E4F534A, kBin = 0x004E4942;

// A GLB with the given chunks. pad: align chunks to 4 bytes as the spec asks.
inline Bytes make_glb(const std::string& json, const Bytes& bin, bool pad = true) {
  std::string j = json;
  Bytes b = bin;
  if (pad) {
    while (j.size() % 4) j += ' ';
    while (b.size() % 4) b.push_back(0);
  }
  Bytes out;
  put32(&out, 0x46546C67);
  put32(&out, 2);
  put32(&out, 0);  // total, set below
  put32(&out, std::uint32_t(j.size()));
  put32(&out, kJson);
  out.insert(out.end(), j.begin(), j.end());
  if (!b.empty()) {
    put32(&out, std::uint32_t(b.size()));
    put32(&out, kBin);
    out.insert(out.end(), b.begin(), b.end());
  }
  set32(&out, 8, std::uint32_t(out.size()));
  return out;
}

// One triangle in a GLB BIN chunk: 3 float3 positions then 3 byte indices (39 bytes).
inline Bytes triangle_bin() {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  Bytes b(reinterpret_cast<const unsigned char*>(pos), reinterpret_cast<const unsigned char*>(pos) + 36);
  for (unsigned char i : {0, 1, 2}) b.push_back(i);
  return b;
}

inline std::string triangle_glb_json(std::size_t byte_length = 39) {
  return R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(byte_length) +
         R"(}],"bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":3}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},)"
         R"({"bufferView":1,"componentType":5121,"count":3,"type":"SCALAR"}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
}

// The loader's message, or "" when it loads. Any other exception escapes.
inline std::string load_error(const std::string& path) {
  try {
    load_gltf(path);
  } catch (const vsl::Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace vsl::gltf_test
