#include "render/renderer.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/fullscreen_pass.h"
#include "gpu/resources.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/background.h"
#include "render/columns.h"
#include "render/direct.h"
#include "render/gbuffer_pass.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "render/progressive.h"
#include "render/scene_gpu.h"

namespace vsl {

Renderer::Renderer(Context* ctx, const Scene& scene) : ctx_(ctx), scene_(scene) {}

Renderer::~Renderer() = default;

const RayScene& Renderer::rays() {
  if (!rays_) rays_ = std::make_unique<RayScene>(scene_);
  return *rays_;
}

Context& Renderer::context(const RenderSettings& s) {
  if (!ctx_) fail("--method ", method_name(s.method), " needs a Vulkan device");
  return *ctx_;
}

void Renderer::precompile_columns(const RenderSettings& s) { vsl::precompile_columns(context(s), scene_, s); }

SceneGpu& Renderer::gpu_scene(const RenderSettings& s) {
  if (!gpu_ || gpu_simplify_ != s.shadow_simplify) {
    targets_.clear();  // their G-buffers refer to the old GPU scene
    gpu_ = std::make_unique<SceneGpu>(context(s), scene_, s.shadow_simplify);
    gpu_simplify_ = s.shadow_simplify;
  }
  return *gpu_;
}

Renderer::Target& Renderer::target(const RenderSettings& s) {
  SceneGpu& g = gpu_scene(s);
  for (std::size_t i = 0; i < targets_.size(); ++i)
    if (targets_[i].width == s.width && targets_[i].height == s.height) {
      std::rotate(targets_.begin(), targets_.begin() + long(i), targets_.begin() + long(i) + 1);
      return targets_.front();
    }
  const auto& limits = ctx_->properties().limits;
  if (uint32_t(s.width) > limits.maxImageDimension2D || uint32_t(s.height) > limits.maxImageDimension2D)
    fail("--res ", s.width, "x", s.height, " exceeds this device's limit of ", limits.maxImageDimension2D);
  Target t;
  t.width = s.width, t.height = s.height;
  t.gbuffer = std::make_unique<GbufferPass>(*ctx_, g, uint32_t(s.width), uint32_t(s.height));
  ImageDesc ad;
  ad.width = uint32_t(s.width);
  ad.height = uint32_t(s.height);
  ad.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (FullscreenPass::supported(*ctx_)) ad.usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  t.accum = std::make_unique<Image2D>(*ctx_, ad);
  if (targets_.size() >= 2) targets_.pop_back();
  targets_.insert(targets_.begin(), std::move(t));
  return targets_.front();
}

GbufferPass& Renderer::gbuffer(const RenderSettings& s) { return *target(s).gbuffer; }

Image2D& Renderer::accumulation(const RenderSettings& s) { return *target(s).accum; }

RenderResult Renderer::render(const RenderSettings& s, const RenderHooks& hooks) {
  RenderResult r;
  if (s.method == Method::Pt) {
    PathTracerOptions po = path_tracer_options(s);
    po.on_checkpoint = hooks.on_checkpoint;
    po.on_progress = hooks.on_progress;
    po.stop = hooks.stop;
    PathTraceResult pt = path_trace(scene_, rays(), po);
    r.image = std::move(pt.image);
    r.stats.host_seconds.emplace_back("path_trace", pt.seconds);
    r.stats.path_tracer = {pt.passes, pt.paths, pt.rays, pt.threads, pt.seconds};
    return r;  // the path tracer sees the environment itself
  }
  if (s.method == Method::VslProgressive) return render_progressive(*this, s, hooks);
  if (s.method == Method::Direct) {
    r = render_direct(context(s), scene_, s, gpu_scene(s), gbuffer(s), accumulation(s));
  } else {
    check_many_light_limits(context(s), s);
    const auto t = std::chrono::steady_clock::now();
    const RayScene& bvh = rays();
    const double t_bvh = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    r = render_many(*ctx_, scene_, s, bvh, gpu_scene(s), gbuffer(s), accumulation(s));
    r.stats.host_seconds.insert(r.stats.host_seconds.begin(), {"bvh", t_bvh});
  }
  if (scene_.environment.present()) add_environment_background(r.image, scene_, rays(), s);
  return r;
}

RenderResult Renderer::render_lights(const RenderSettings& s, const std::vector<shader::VslLight>& lights) {
  return vsl::render_lights(context(s), scene_, s, lights, rays(), gpu_scene(s), gbuffer(s), accumulation(s));
}

RenderResult render(Context& ctx, const Scene& scene, const RenderSettings& s) {
  return Renderer(&ctx, scene).render(s);
}

RenderResult render_lights(Context& ctx, const Scene& scene, const RenderSettings& s,
                           const std::vector<shader::VslLight>& lights) {
  return Renderer(&ctx, scene).render_lights(s, lights);
}

}  // namespace vsl
