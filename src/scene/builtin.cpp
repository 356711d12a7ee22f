// Built-in scene names: the *.gltf files of the asset directory.
#include "scene/builtin.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "scene/gltf_loader.h"

#ifndef VSL_ASSET_DIR
#error "VSL_ASSET_DIR must be defined by the build (see src/CMakeLists.txt)"
#endif

namespace vsl {
namespace {

namespace fs = std::filesystem;

fs::path asset_dir() {
  const char* env = std::getenv("VSL_ASSETS");
  return (env && *env) ? fs::path(env) : fs::path(VSL_ASSET_DIR);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(asset_dir(), ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_regular_file(type_ec) && it->path().extension() == ".gltf")
      names.push_back(it->path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string resolve_scene(const std::string& name_or_path) {
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const std::string ext = lower(fs::path(name_or_path).extension().string());
  if (ext == ".gltf" || ext == ".glb") return name_or_path;  // load_gltf names what is wrong
  const fs::path builtin = asset_dir() / (name_or_path + ".gltf");
  if (!name_or_path.empty() && fs::is_regular_file(builtin, ec)) return builtin.string();
  std::string list;
  for (const std::string& n : builtin_scene_names()) list += (list.empty() ? "" : ", ") + n;
  if (list.empty()) fail("unknown scene '", name_or_path, "' (no built-in scenes in ", asset_dir().string(), ")");
  fail("unknown scene '", name_or_path, "' (built-in: ", list, ")");
}

Scene load_scene(const std::string& name_or_path) {
  Scene scene = load_gltf(resolve_scene(name_or_path));
  scene.source = name_or_path;
  return scene;
}

}  // namespace vsl
