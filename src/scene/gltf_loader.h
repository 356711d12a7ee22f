// glTF 2.0 (.gltf / .glb) loading into the flattened world-space Scene.
#pragma once

#include <string>

#include "scene/scene.h"

namespace vsl {

// Loads a .gltf or .glb file: meshes flattened to world space, materials with
// the supported KHR extensions, base colour textures, perspective cameras and
// KHR_lights_punctual lights; a default camera when the file has none.
// Malformed input throws vsl::Error with one line,
// "<path>: <object>: <what is wrong>", e.g.
// "bad.gltf: accessor 3: range [0, 4800) exceeds bufferView 1 (length 4000)".
Scene load_gltf(const std::string& path);

}  // namespace vsl
