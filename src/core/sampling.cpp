#include "core/sampling.h"

#include <cmath>

#include "core/random.h"

namespace vsl {

glm::vec2 pixel_jitter(std::uint32_t index, std::uint32_t count, std::uint64_t seed) {
  if (count <= 1) return glm::vec2(0.5f);
  // 1/phi2 and 1/phi2^2, phi2 the plastic number.
  constexpr double a1 = 0.7548776662466927;
  constexpr double a2 = 0.5698402909980532;
  Pcg32 rng(seed, 0x9e3779b9u);
  const double r1 = rng.uniform();
  const double r2 = rng.uniform();
  double x = r1 + a1 * (index + 1);
  double y = r2 + a2 * (index + 1);
  return glm::vec2(float(x - std::floor(x)), float(y - std::floor(y)));
}

}  // namespace vsl
