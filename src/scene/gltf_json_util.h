// Shared by the raw-JSON checks (gltf_json.cpp, gltf_compression_json.cpp).
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/gltf_internal.h"

namespace vsl::gltf {

using json = nlohmann::json;

inline const json* member(const json& o, const char* key) {
  if (!o.is_object()) return nullptr;
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

inline std::uint64_t unsigned_or(const json& o, const char* key, std::uint64_t fallback) {
  const json* v = member(o, key);
  return v && v->is_number_unsigned() ? v->get<std::uint64_t>() : fallback;
}

// Whether extensionsUsed or extensionsRequired names ext.
inline bool declares(const json& root, const char* ext) {
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    const json* list = member(root, key);
    if (!list || !list->is_array()) continue;
    for (const json& e : *list)
      if (e.is_string() && e.get<std::string>() == ext) return true;
  }
  return false;
}

// gltf_compression_json.cpp: reads the EXT_meshopt_compression and
// KHR_draco_mesh_compression objects into facts and checks every number and
// range they hold; bufferViews reading a placeholder buffer must be meshopt ones.
void check_compression(const Ctx& ctx, const json& root, JsonFacts* facts);

}  // namespace vsl::gltf
