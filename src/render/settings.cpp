#include "render/settings.h"

namespace vsl {

const char* method_name(Method m) {
  switch (m) {
    case Method::Vsl: return "vsl";
    case Method::Vpl: return "vpl";
    case Method::VplClamped: return "vpl-clamped";
    case Method::Direct: return "direct";
    case Method::Pt: return "pt";
  }
  return "?";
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
