// Building scenes in code (tests and benchmarks): quads and subdivided
// grids of counter-clockwise triangles.
#pragma once

#include <cstdint>

#include "scene/scene.h"

namespace vsl {

// A quad of two counter-clockwise triangles (0,1,2), (0,2,3), one normal.
void add_quad(Scene& s, const glm::vec3 (&corners)[4], glm::vec3 normal, int material);

// A grid of nu x nv cells (2 nu nv triangles) spanning origin + [0,1]u + [0,1]v,
// facing normalize(cross(u, v)).
void add_grid(Scene& s, glm::vec3 origin, glm::vec3 u, glm::vec3 v, int nu, int nv, int material);

}  // namespace vsl
