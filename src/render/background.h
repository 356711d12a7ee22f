// What the camera sees of the environment: at every pixel sample whose ray
// leaves the scene, the environment's radiance, at the raster's pixel
// positions (the same ones the G-buffer and the path tracer use).
#pragma once

#include "core/image.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace vsl {

class RayScene;

// Adds it to `img` (the GPU methods' output); nothing without an
// environment or with --indirect-only (it is emission seen directly).
void add_environment_background(Image& img, const Scene& scene, const RayScene& rays, const RenderSettings& s);
void add_environment_background(Image& img, const Scene& scene, const RenderSettings& s);

}  // namespace vsl
