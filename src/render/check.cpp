#include "render/check.h"

#include <cmath>

#include "render/readback.h"

namespace vsl {

namespace {
std::size_t count(const float* v, std::size_t n) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) bad += std::isfinite(v[i]) ? 0 : 1;
  return bad;
}
}  // namespace

std::size_t nonfinite_lights(const std::vector<shader::VslLight>& lights) {
  static_assert(sizeof(shader::VslLight) % sizeof(float) == 0);
  return count(reinterpret_cast<const float*>(lights.data()), lights.size() * sizeof(shader::VslLight) / sizeof(float));
}

std::size_t nonfinite_matrix(const ReducedMatrix& m) {
  return count(reinterpret_cast<const float*>(m.rgb.data()), m.rgb.size() * 3);
}

std::size_t nonfinite_gbuffer(Context& ctx, const GbufferPass& g, VkRect2D area) {
  std::size_t bad = 0;
  for (int i = 0; i < GBUF_COUNT; ++i) bad += read_back(ctx, g.image(i), area).count_nonfinite();
  return bad;
}

}  // namespace vsl
