// Everything a render needs besides the scene, and what it reports back.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vsl {

struct RenderSettings {
  int width = 512;
  int height = 512;
  int spp = 1;                 // jittered G-buffer samples per pixel
  std::uint64_t seed = 1;
  int area_samples = 64;       // shadow-mapped point samples over all area emitters
  int shadow_resolution = 512; // texels per shadow-map side
  float normal_offset = 1.5f;  // shadow normal offset, in texels
  std::size_t shadow_memory = std::size_t(256) << 20;  // bytes of shadow maps per batch
  bool quiet = false;
};

struct RenderStats {
  std::vector<std::pair<std::string, double>> stage_seconds;  // GPU time per stage
  std::size_t lights = 0;       // shadow-mapped lights (punctual + area samples)
  std::size_t shadow_maps = 0;  // rendered views (cube faces and ortho maps)
  int batches = 0;
  void add_time(const std::string& stage, double seconds);
  double time(const std::string& stage) const;
};

}  // namespace vsl
