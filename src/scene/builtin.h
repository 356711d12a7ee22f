// Built-in scenes: a name maps to <asset dir>/<name>.gltf, where the asset
// dir is VSL_ASSET_DIR (a compile definition) unless $VSL_ASSETS is set.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace vsl {

// The *.gltf files in the asset dir, without extension, sorted.
std::vector<std::string> builtin_scene_names();

// The argument itself when it is an existing file or ends in .gltf/.glb;
// otherwise the built-in scene's path. An unknown name throws
// "unknown scene 'foo' (built-in: cornell, cornell-glossy, ...)".
std::string resolve_scene(const std::string& name_or_path);

// resolve_scene + load_gltf; Scene::source is the name as given.
Scene load_scene(const std::string& name_or_path);

}  // namespace vsl
