// What the viewer shows: the scene (reloadable), rendered by one Renderer
// per load, as `vsl render` renders (the path tracer one pass per call), and
// the conversions to the window's 8-bit pixels and to screenshot files.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "gpu/context.h"
#include "render/renderer.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace vsl {

class FrameSource {
 public:
  FrameSource(Context& ctx, std::function<Scene()> load);
  // Loads again; throws before replacing anything, so a bad file keeps the old scene.
  void reload();
  const Scene& scene() const { return scene_; }
  void set_camera(const Camera& c);
  Image render(const RenderSettings& s, RenderStats& stats);
  Renderer& renderer() { return *renderer_; }

 private:
  Context& ctx_;
  std::function<Scene()> load_;
  Scene scene_;
  std::unique_ptr<Renderer> renderer_;  // one per scene load: its BVH, GPU scene and G-buffer persist
};

// 8-bit sRGB RGBA of the image scaled by 2^exposure.
std::vector<std::uint8_t> to_display(const Image& img, float exposure);

// Writes FILE (.exr or .png) and its twin with the other extension; returns
// "A and B" for messages.
std::string write_screenshot(const std::string& path, const Image& img, float exposure);

}  // namespace vsl
