#include "view/viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "core/image.h"
#include "gpu/check.h"
#include "gpu/context.h"
#include "scene/camera.h"
#include "view/camera_control.h"
#include "view/frame_source.h"
#include "view/gui.h"
#include "view/input.h"
#include "view/panel.h"
#include "view/presenter.h"
#include "core/running_mean.h"
#include "render/budget.h"
#include "render/progressive.h"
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
  ContextOptions co = cfg.context;
  co.instance_extensions = Window::instance_extensions();
  co.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  co.make_surface = [&](VkInstance inst) { return window.create_surface(inst); };
  co.quiet = cfg.render.quiet;
  Context ctx(co);
  ViewerResult result;
  {
    FrameSource renderer(ctx, cfg.load);
    int fb_w = 0, fb_h = 0;
    window.framebuffer_size(fb_w, fb_h);
    Presenter presenter(ctx, std::max(fb_w, 1), std::max(fb_h, 1));
    Gui gui(ctx, window.handle(), presenter.render_pass(), presenter.min_image_count(), presenter.image_count());
    CameraControl control(active_camera(renderer.scene()), renderer.scene().bounds);

    RenderSettings settings = cfg.render;
    settings.quiet = true;
    // The viewer's vsl is progressive while the camera rests (its batches
    // are progressive_pass's passes): one name for both in its menu.
    if (settings.method == Method::VslProgressive) settings.method = Method::Vsl;
    float exposure = cfg.exposure;
    float budget = float(cfg.budget);
    std::optional<RenderSettings> chosen;  // --budget's choice for this accumulation
    RunningMean progressive;
    Image shown;
    RenderStats stats;
    Input input(window);
    PanelInfo info;
    info.device = ctx.device_name();
    std::vector<double> preview_times, batch_times;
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
      const InputEvents ev =
          input.update(control, script, result.frames, dt, gui.wants_mouse(), gui.wants_keyboard());
      const bool moved = ev.moved;
      if (ev.screenshot) screenshot_now = true;
      if (ev.print) print_camera = true;
      if (ev.reload) {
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
      if (print_camera) {
        std::printf("vsl render %s %s\n", cfg.scene_name.c_str(), camera_render_flags(control.camera()).c_str());
        std::fflush(stdout);
        print_camera = false;
      }
      info.stats = &stats;
      info.batches = progressive.count();
      info.relative_error = progressive.relative_error();
      if (draw_panel(settings, exposure, budget, info)) restart = true;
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
        chosen.reset();
      }
      const auto t_render = Clock::now();
      if (moved) {
        shown = renderer.render(preview_settings(full), stats);
        preview_times.push_back(seconds_since(t_render));
        info.preview = true;
      } else if (budget > 0.0f && chosen && accumulation_seconds + batch_times.back() > budget) {
        // The budget is spent: show the mean, render nothing more.
        glfwWaitEventsTimeout(0.05);
      } else {
        if (budget > 0.0f && !chosen) {
          try {
            const BudgetPlan plan = plan_budget(renderer.renderer(), &ctx, renderer.scene(), full, budget);
            chosen = plan.settings;
            chosen->spp = 1, chosen->time_limit = 0.0;
            info.budget_choice = result.budget_choice = describe(plan);
          } catch (const Error& e) {  // a budget too short to plan in: the settings as set, still stopped at it
            chosen = full;
            info.budget_choice = result.budget_choice = e.what();
          }
        }
        // Batch k is pass k of a progressive render: its own light set,
        // clustering and pixel jitter, and for VSL a radius that shrinks, so
        // that the mean converges to the unbiased image.
        const RenderSettings& pass = chosen ? *chosen : full;
        progressive.add(renderer.render(progressive_pass(pass, progressive.count()), stats));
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
