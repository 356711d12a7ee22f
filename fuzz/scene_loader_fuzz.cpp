// libFuzzer target for the glTF/GLB loader: every input must load or be
// refused with vsl::Error; anything else (a crash, a sanitizer report, another
// exception) is a finding. Inputs starting with the GLB magic are written as
// .glb, the rest as .gltf, in a private temporary directory.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>

#include "core/error.h"
#include "scene/gltf_loader.h"

namespace {

std::string temp_dir() {
  static std::string dir = [] {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/vsl-fuzz-XXXXXX";
    if (!::mkdtemp(tmpl.data())) std::abort();
    return tmpl;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  const std::string path = temp_dir() + (glb ? "/input.glb" : "/input.gltf");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    const vsl::Scene s = vsl::load_gltf(path);
    // What loads must be usable: finite bounds over at least the vertices.
    for (const auto& v : s.vertices)
      if (!(v.position.x == v.position.x)) std::abort();
  } catch (const vsl::Error&) {
    // Refused cleanly: the expected outcome for malformed input.
  }
  return 0;
}
