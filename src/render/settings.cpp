#include "render/settings.h"

#include <cstdint>

#include "core/sampling.h"

namespace vsl {

const char* method_name(Method m) {
  switch (m) {
    case Method::Vsl: return "vsl";
    case Method::Vpl: return "vpl";
    case Method::VplClamped: return "vpl-clamped";
    case Method::Direct: return "direct";
    case Method::Pt: return "pt";
    case Method::VslProgressive: return "vsl-progressive";
  }
  return "?";
}

glm::vec2 gbuffer_jitter(const RenderSettings& s, int sample) {
  if (s.pixel_centres) return glm::vec2(0.5f);
  if (s.jitter_pass < 0) return pixel_jitter(uint32_t(sample), uint32_t(s.spp), s.seed);
  const std::uint64_t index = std::uint64_t(s.jitter_pass) * std::uint64_t(s.spp) + std::uint64_t(sample);
  return pixel_jitter(uint32_t(index), UINT32_MAX, 0);
}

void RenderStats::add_time(const std::string& stage, double seconds) {
  for (auto& [name, t] : stage_seconds)
    if (name == stage) { t += seconds; return; }
  stage_seconds.emplace_back(stage, seconds);
}

double RenderStats::time(const std::string& stage) const {
  for (const auto& [name, t] : stage_seconds)
    if (name == stage) return t;
  return 0.0;
}

}  // namespace vsl
