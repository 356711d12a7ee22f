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

namespace {
void add_named(std::vector<std::pair<std::string, double>>& to, const std::string& stage, double seconds) {
  for (auto& [name, t] : to)
    if (name == stage) { t += seconds; return; }
  to.emplace_back(stage, seconds);
}
}  // namespace

void RenderStats::add_time(const std::string& stage, double seconds) { add_named(stage_seconds, stage, seconds); }

void RenderStats::accumulate(const RenderStats& pass) {
  for (const auto& [name, t] : pass.stage_seconds) add_named(stage_seconds, name, t);
  for (const auto& [name, t] : pass.host_seconds) add_named(host_seconds, name, t);
  lights = pass.lights;
  shadow_maps += pass.shadow_maps;
  shadow_triangles += pass.shadow_triangles;
  batches += pass.batches;
  virtual_lights += pass.virtual_lights;
  rows += pass.rows;
  columns += pass.columns;
  nonfinite.insert(nonfinite.end(), pass.nonfinite.begin(), pass.nonfinite.end());
}

double RenderStats::time(const std::string& stage) const {
  for (const auto& [name, t] : stage_seconds)
    if (name == stage) return t;
  return 0.0;
}

}  // namespace vsl
