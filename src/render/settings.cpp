#include "render/settings.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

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

PixelRect crop_rect(const RenderSettings& s) {
  const auto at = [](double f, int n) { return std::clamp(int(std::ceil(f * double(n))), 0, n); };
  return {at(s.crop[0], s.width), at(s.crop[2], s.height), at(s.crop[1], s.width), at(s.crop[3], s.height)};
}

bool cropped(const RenderSettings& s) {
  const PixelRect r = crop_rect(s);
  return r.x0 != 0 || r.y0 != 0 || r.x1 != s.width || r.y1 != s.height;
}

int pass_range_end(const RenderSettings& s) { return s.pass_end > 0 ? s.pass_end : s.spp; }

std::string settings_key(const RenderSettings& s) {
  std::ostringstream o;
  o.precision(9);
  o << "method " << method_name(s.method) << " res " << s.width << "x" << s.height << " spp " << s.spp << " seed "
    << s.seed << " cluster_seed " << s.cluster_seed << " lights " << s.lights << " rows " << s.rows << " cols "
    << s.cols << " rows_on " << int(s.rows_device) << " columns_pass " << int(s.columns_pass) << " radius_k "
    << s.radius_k << " radius_scale " << s.radius_scale << " radius_alpha " << s.radius_alpha << " vsl_samples "
    << s.vsl_samples << " vsl_crease " << s.vsl_crease << " clamp " << s.clamp << " indirect_only "
    << s.indirect_only << " max_depth " << s.max_depth << " light_shadow_res " << s.light_shadow_resolution
    << " mrcs_mix " << s.mrcs_uniform_mix << " jitter_pass " << s.jitter_pass << " pixel_centres "
    << s.pixel_centres << " area_samples " << s.area_samples << " env_samples " << s.env_samples << " shadow_res "
    << s.shadow_resolution << " normal_offset " << s.normal_offset << " shadow_simplify " << s.shadow_simplify
    << " shadow_cull " << s.shadow_cull << " light_cull " << s.light_cull << " shadow_memory " << s.shadow_memory;
  return o.str();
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
double named(const std::vector<std::pair<std::string, double>>& times, const std::string& stage) {
  for (const auto& [name, t] : times)
    if (name == stage) return t;
  return 0.0;
}
}  // namespace

void RenderStats::add_time(const std::string& stage, double seconds) { add_named(stage_seconds, stage, seconds); }

void RenderStats::accumulate(const RenderStats& pass) {
  for (const auto& [name, t] : pass.stage_seconds) add_named(stage_seconds, name, t);
  for (const auto& [name, t] : pass.host_seconds) add_named(host_seconds, name, t);
  lights = pass.lights;
  shadow_maps += pass.shadow_maps;
  shadow_triangles += pass.shadow_triangles;
  tile_light_pairs_kept += pass.tile_light_pairs_kept;
  tile_light_pairs += pass.tile_light_pairs;
  tile_light_pairs_cone_only += pass.tile_light_pairs_cone_only;
  batches += pass.batches;
  virtual_lights += pass.virtual_lights;
  rows += pass.rows;
  columns += pass.columns;
  mrcs_empty_columns += pass.mrcs_empty_columns;
  if (pass.mrcs_largest_weight > mrcs_largest_weight) {
    mrcs_largest_weight = pass.mrcs_largest_weight;
    mrcs_largest_weight_cluster = pass.mrcs_largest_weight_cluster;
  }
  mrcs_max_weight_over_size = std::max(mrcs_max_weight_over_size, pass.mrcs_max_weight_over_size);
  nonfinite.insert(nonfinite.end(), pass.nonfinite.begin(), pass.nonfinite.end());
}

double RenderStats::time(const std::string& stage) const { return named(stage_seconds, stage); }
double RenderStats::host_time(const std::string& stage) const { return named(host_seconds, stage); }

}  // namespace vsl
