// One stateful renderer per (Context, Scene): it keeps what outlives a
// frame, so the viewer's frames and a sweep's renders rebuild nothing they
// can reuse:
//  - scene lifetime: the Embree BVH, the GPU scene (rebuilt only when
//    --shadow-simplify changes), and the pipelines (cached by the Context);
//  - resolution lifetime: the G-buffer and the accumulation image, for the
//    two latest resolutions (the viewer alternates a preview and the full
//    frame).
// render() dispatches every method: direct, the many-light methods, and
// the CPU path tracer (which needs no Context).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include "core/image.h"
#include "render/settings.h"
#include "scene/scene.h"
#include "shared/light.h"

namespace vsl {

class Context;
class GbufferPass;
class Image2D;
class RayScene;
class SceneGpu;

struct RenderResult {
  Image image;
  RenderStats stats;
};

// What a progressive render (pt, vsl-progressive) reports as it goes (vsl
// render's progress, checkpoints and Ctrl-C).
struct RenderHooks {
  std::function<void(const Image&, int passes)> on_checkpoint;
  std::function<void(int passes, int total)> on_progress;
  const std::atomic<bool>* stop = nullptr;
};

class Renderer {
 public:
  // ctx may be null: then only Method::Pt renders. The scene must outlive
  // the renderer; its camera may change between renders, its geometry not.
  Renderer(Context* ctx, const Scene& scene);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  RenderResult render(const RenderSettings& settings, const RenderHooks& hooks = {});
  // The rows, clustering and columns for a given light set (tests and
  // benchmarks inject their own lights).
  RenderResult render_lights(const RenderSettings& settings, const std::vector<shader::VslLight>& lights);

  const RayScene& rays();  // built on first use

  // Builds the columns' pipelines for these settings now, on this thread (a
  // many-light render otherwise builds them beside its rows, which a caller
  // timing the rows does not want).
  void precompile_columns(const RenderSettings& settings);

 private:
  SceneGpu& gpu_scene(const RenderSettings& s);
  GbufferPass& gbuffer(const RenderSettings& s);
  Image2D& accumulation(const RenderSettings& s);
  Context& context(const RenderSettings& s);

  Context* ctx_;
  const Scene& scene_;
  std::unique_ptr<RayScene> rays_;
  std::unique_ptr<SceneGpu> gpu_;
  float gpu_simplify_ = -1.0f;
  struct Target {
    int width = 0, height = 0;
    std::unique_ptr<GbufferPass> gbuffer;
    std::unique_ptr<Image2D> accum;
  };
  Target& target(const RenderSettings& s);
  std::vector<Target> targets_;  // most recent first, at most two
};

// One-shot forms: a Renderer for one call.
RenderResult render(Context& ctx, const Scene& scene, const RenderSettings& settings);
RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& settings,
                           const std::vector<shader::VslLight>& lights);

}  // namespace vsl
