#include "view/viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "core/image.h"
#include "gpu/check.h"
#include "gpu/context.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/many_light.h"
#include "scene/camera.h"
#include "view/camera_control.h"
#include "view/gui.h"
#include "view/panel.h"
#include "view/presenter.h"
#include "view/progressive.h"
#include "view/script.h"
#include "view/window.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<std::uint8_t> to_display(const Image& img, float exposure) {
  std::vector<std::uint8_t> out(std::size_t(img.width) * img.height * 4);
  const float scale = std::exp2(exposure);
  for (std::size_t i = 0; i < out.size() / 4; ++i) {
    for (int c = 0; c < 3; ++c) out[4 * i + c] = to_srgb8(img.rgba[4 * i + c] * scale);
    out[4 * i + 3] = 255;
  }
  return out;
}

// Edge-triggered keys: true once per press.
struct Keys {
  bool down[GLFW_KEY_LAST + 1] = {};
  bool pressed(GLFWwindow* w, int key) {
    const bool now = glfwGetKey(w, key) == GLFW_PRESS;
    const bool edge = now && !down[key];
    down[key] = now;
    return edge;
  }
};

// Writes FILE (.exr or .png) and its twin with the other extension.
std::string write_screenshot(const std::string& path, const Image& img, float exposure) {
  std::filesystem::path exr(path), png(path);
  exr.replace_extension(".exr");
  png.replace_extension(".png");
  write_exr(exr.string(), img, {{"vsl:source", "vsl view"}});
  write_png(png.string(), img, exposure);
  return exr.string() + " and " + png.string();
}

class Renderer {
 public:
  Renderer(Context& ctx, const std::function<Scene()>& load) : ctx_(ctx), load_(load) { reload(); }
  void reload() {
    Scene s = load_();  // throws before anything is replaced: a bad file keeps the old scene
    rays_.reset();
    scene_ = std::move(s);
  }
  const Scene& scene() const { return scene_; }
  void set_camera(const Camera& c) {
    if (scene_.cameras.empty()) scene_.cameras.push_back(c);
    else scene_.cameras[0] = c;
  }
  Image render(const RenderSettings& s, RenderStats& stats) {
    if (s.method != Method::Pt) {
      RenderResult r = vsl::render(ctx_, scene_, s);
      stats = r.stats;
      return std::move(r.image);
    }
    if (!rays_) rays_ = std::make_unique<RayScene>(scene_);
    PathTracerOptions po;
    po.width = s.width, po.height = s.height, po.spp = 1, po.seed = s.seed, po.indirect_only = s.indirect_only;
    const auto t0 = Clock::now();
    PathTraceResult r = path_trace(scene_, *rays_, po);
    stats = RenderStats{};
    stats.host_seconds.push_back({"path_trace", seconds_since(t0)});
    return std::move(r.image);
  }

 private:
  Context& ctx_;
  std::function<Scene()> load_;
  Scene scene_;
  std::unique_ptr<RayScene> rays_;
};

}  // namespace

RenderSettings preview_settings(const RenderSettings& full) {
  RenderSettings p = full;
  p.width = std::max(1, full.width / 4);
  p.height = std::max(1, full.height / 4);
  p.lights = std::min<std::uint64_t>(full.lights, 1000);
  p.rows = std::min(full.rows, 16);
  p.cols = full.cols == 0 ? 8 : std::min(full.cols, 8);
  p.light_shadow_resolution = std::min(full.light_shadow_resolution, 128);
  p.area_samples = std::min(full.area_samples, 8);
  p.shadow_resolution = std::min(full.shadow_resolution, 256);
  p.spp = 1;
  return p;
}

ViewerResult run_viewer(const ViewerConfig& cfg) {
  const std::vector<ScriptAction> script = cfg.camera_path.empty() ? std::vector<ScriptAction>{}
                                                                   : read_script(cfg.camera_path);
  if (!cfg.screenshot.empty()) check_writable(cfg.screenshot);
  if (!cfg.window_shot.empty()) check_writable(cfg.window_shot);
  Window window(cfg.render.width, cfg.render.height, "vsl view: " + cfg.scene_name);
  ContextOptions co;
  co.device = cfg.device;
  co.validation = cfg.validation;
  co.sync_validation = cfg.sync_validation;
  co.instance_extensions = Window::instance_extensions();
  co.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  co.make_surface = [&](VkInstance inst) { return window.create_surface(inst); };
  co.quiet = cfg.render.quiet;
  Context ctx(co);
  ViewerResult result;
  {
    Renderer renderer(ctx, cfg.load);
    int fb_w = 0, fb_h = 0;
    window.framebuffer_size(fb_w, fb_h);
    Presenter presenter(ctx, std::max(fb_w, 1), std::max(fb_h, 1));
    Gui gui(ctx, window.handle(), presenter.render_pass(), presenter.min_image_count(), presenter.image_count());
    CameraControl control(active_camera(renderer.scene()), renderer.scene().bounds);

    RenderSettings settings = cfg.render;
    settings.quiet = true;
    float exposure = cfg.exposure;
    Progressive progressive;
    Image shown;
    RenderStats stats;
    Keys keys;
    PanelInfo info;
    info.device = ctx.device_name();
    std::vector<double> preview_times, batch_times;
    double last_x = 0.0, last_y = 0.0;
    glfwGetCursorPos(window.handle(), &last_x, &last_y);
    bool restart = true, screenshot_now = false, print_camera = false;
    int screenshots = 0;
    double dt = 0.0, accumulation_seconds = 0.0;

    while (!window.should_close() && (cfg.frames == 0 || result.frames < cfg.frames)) {
      const auto t_frame = Clock::now();
      glfwPollEvents();
      window.framebuffer_size(fb_w, fb_h);
      if (fb_w == 0 || fb_h == 0) {  // minimised: wait, draw nothing
        glfwWaitEventsTimeout(0.1);
        continue;
      }
      gui.begin_frame();
      bool moved = false;
      GLFWwindow* w = window.handle();
      // Scripted actions come first, one per frame.
      if (std::size_t(result.frames) < script.size()) {
        const ScriptAction& a = script[std::size_t(result.frames)];
        using K = ScriptAction::Kind;
        constexpr float kDeg = float(M_PI / 180.0);
        switch (a.kind) {
          case K::Orbit: control.orbit(a.v[0] * kDeg, a.v[1] * kDeg), moved = true; break;
          case K::Pan: control.pan(a.v[0], a.v[1]), moved = true; break;
          case K::Zoom: control.zoom(a.v[0]), moved = true; break;
          case K::Fly: control.fly({a.v[0], a.v[1], a.v[2]}), moved = true; break;
          case K::Reset: control.reset(), moved = true; break;
          case K::Resize: window.resize(int(a.v[0]), int(a.v[1])); break;
          case K::Rest: break;
          case K::Print: print_camera = true; break;
        }
      }
      double x = 0.0, y = 0.0;
      glfwGetCursorPos(w, &x, &y);
      const float dx = float(x - last_x), dy = float(y - last_y);
      last_x = x, last_y = y;
      if (!gui.wants_mouse()) {
        if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && (dx != 0.0f || dy != 0.0f))
          control.orbit(-dx * 0.005f, dy * 0.005f), moved = true;
        if ((glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
             glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) &&
            (dx != 0.0f || dy != 0.0f))
          control.pan(dx / float(fb_h), -dy / float(fb_h)), moved = true;
        const float scroll = window.take_scroll();
        if (scroll != 0.0f) control.zoom(scroll), moved = true;
      } else {
        window.take_scroll();
      }
      if (!gui.wants_keyboard()) {
        const float step = control.scene_size() * 0.5f * float(std::clamp(dt, 0.01, 0.1));
        glm::vec3 fly(0.0f);
        if (glfwGetKey(w, GLFW_KEY_W) == GLFW_PRESS) fly.z += step;
        if (glfwGetKey(w, GLFW_KEY_S) == GLFW_PRESS) fly.z -= step;
        if (glfwGetKey(w, GLFW_KEY_D) == GLFW_PRESS) fly.x += step;
        if (glfwGetKey(w, GLFW_KEY_A) == GLFW_PRESS) fly.x -= step;
        if (glfwGetKey(w, GLFW_KEY_E) == GLFW_PRESS) fly.y += step;
        if (glfwGetKey(w, GLFW_KEY_Q) == GLFW_PRESS) fly.y -= step;
        if (fly != glm::vec3(0.0f)) control.fly(fly), moved = true;
        if (keys.pressed(w, GLFW_KEY_R)) control.reset(), moved = true;
        if (keys.pressed(w, GLFW_KEY_C)) print_camera = true;
        if (keys.pressed(w, GLFW_KEY_F12)) screenshot_now = true;
        if (keys.pressed(w, GLFW_KEY_ESCAPE)) window.request_close();
        if (keys.pressed(w, GLFW_KEY_F5)) {
          try {
            renderer.reload();
            control = CameraControl(active_camera(renderer.scene()), renderer.scene().bounds);
            info.message = "reloaded " + cfg.scene_name;
            restart = true;
          } catch (const Error& e) {
            info.message = std::string("reload failed, kept the old scene: ") + e.what();
            std::fprintf(stderr, "vsl: %s\n", info.message.c_str());
          }
        }
      }
      if (print_camera) {
        std::printf("vsl render %s %s\n", cfg.scene_name.c_str(), camera_render_flags(control.camera()).c_str());
        std::fflush(stdout);
        print_camera = false;
      }
      info.stats = &stats;
      info.batches = progressive.count();
      info.relative_error = progressive.relative_error();
      if (draw_panel(settings, exposure, info)) restart = true;
      gui.end_frame();

      if (uint32_t(fb_w) != presenter.extent().width || uint32_t(fb_h) != presenter.extent().height) {
        presenter.recreate(fb_w, fb_h);
        gui.set_min_image_count(presenter.min_image_count());
        restart = true;
      }
      renderer.set_camera(control.camera());
      RenderSettings full = settings;
      full.width = int(presenter.extent().width);
      full.height = int(presenter.extent().height);
      if (moved || restart || !progressive.matches(full.width, full.height)) {
        progressive.reset(full.width, full.height);
        result.convergence.clear();
        accumulation_seconds = 0.0;
      }
      const auto t_render = Clock::now();
      if (moved) {
        shown = renderer.render(preview_settings(full), stats);
        preview_times.push_back(seconds_since(t_render));
        info.preview = true;
      } else {
        // Batch k: its own light set and clustering, so the mean converges.
        full.seed = settings.seed + std::uint64_t(progressive.count());
        full.cluster_seed = full.seed;
        progressive.add(renderer.render(full, stats));
        batch_times.push_back(seconds_since(t_render));
        accumulation_seconds += batch_times.back();
        result.convergence.push_back({progressive.count(), accumulation_seconds, progressive.relative_error()});
        shown = progressive.mean();
        info.preview = false;
      }
      restart = false;
      info.width = shown.width, info.height = shown.height;
      if (screenshot_now) {
        const std::string base = cfg.screenshot.empty() ? cfg.scene_name : cfg.screenshot;
        std::filesystem::path p(base);
        const std::string name =
            (p.parent_path() / (p.stem().string() + "-view-" + std::to_string(++screenshots) + ".exr")).string();
        info.message = "wrote " + write_screenshot(name, shown, exposure);
        std::fprintf(stderr, "vsl: %s\n", info.message.c_str());
        screenshot_now = false;
      }
      const bool last = cfg.frames > 0 && result.frames + 1 == cfg.frames;
      if (last && !cfg.window_shot.empty() && !presenter.request_capture())
        fail("view: --window-shot: this swapchain cannot be read back on ", ctx.device_name());
      if (!presenter.present(to_display(shown, exposure), shown.width, shown.height,
                             [&](VkCommandBuffer cb) { gui.record(cb); })) {
        window.framebuffer_size(fb_w, fb_h);
        if (fb_w > 0 && fb_h > 0) presenter.recreate(fb_w, fb_h), gui.set_min_image_count(presenter.min_image_count());
        restart = true;
      }
      ++result.frames;
      dt = seconds_since(t_frame);
      info.frame_seconds = dt;
      if (!cfg.render.quiet && cfg.frames > 0)
        std::fprintf(stderr, "\rview: frame %d/%d (%s, %.0f ms)", result.frames, cfg.frames,
                     info.preview ? "preview" : "batch", dt * 1e3);
    }
    if (!cfg.render.quiet && cfg.frames > 0) std::fprintf(stderr, "\n");
    if (!cfg.screenshot.empty() && shown.valid()) {
      const std::string what = write_screenshot(cfg.screenshot, shown, exposure);
      if (!cfg.render.quiet) std::fprintf(stderr, "vsl: wrote %s\n", what.c_str());
    }
    if (!cfg.window_shot.empty()) {
      std::vector<std::uint8_t> rgb;
      int w = 0, h = 0;
      if (!presenter.take_capture(rgb, w, h)) fail("view: --window-shot: the last frame was not presented");
      write_png_rgb8(cfg.window_shot, w, h, rgb);
    }
    result.batches = progressive.count();
    result.relative_error = progressive.relative_error();
    result.median_preview_seconds = median(preview_times);
    result.median_batch_seconds = median(batch_times);
    VK_CHECK(vkDeviceWaitIdle(ctx.device()));
  }
  result.validation_messages = ctx.validation_messages();
  return result;
}

}  // namespace vsl
