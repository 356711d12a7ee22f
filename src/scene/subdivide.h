// Midpoint subdivision of a scene's non-emissive triangles, for measuring
// how the renderer scales with triangle count on geometry that stays the
// same: each pass splits every such triangle into four at its edge
// midpoints (shared midpoints, so meshes stay watertight), interpolating
// every vertex attribute linearly. Planar triangles keep their exact
// surface; curved ones keep their flat facets. Emitters are left alone so
// that the lights, and their sampling, do not change.
#pragma once

#include <cstddef>

#include "scene/scene.h"

namespace vsl {

// Subdivides until the scene has at least `min_triangles` triangles (none
// when it has them already, or nothing can be split); the last pass splits
// only the largest primitives it needs, so the count lands near the target. Throws vsl::Error if
// the result would not fit 32-bit indices.
void subdivide(Scene& scene, std::size_t min_triangles);

}  // namespace vsl
