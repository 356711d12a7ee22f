#include <cstdio>

#include "app/commands.h"
#include "gpu/context.h"
#include "scene/builtin.h"
#include "view/viewer.h"

namespace vsl {

int cmd_view(const Options& o) {
  ViewerConfig c;
  c.scene_name = o.scene;
  c.load = [&o]() {
    Scene s = load_scene(o.scene);
    apply_camera_flags(o, s);
    return s;
  };
  c.render = o.render;
  c.exposure = o.exposure;
  c.frames = o.frames;
  c.screenshot = o.screenshot;
  c.camera_path = o.camera_path;
  c.device = o.device;
  ContextOptions env;
  apply_validation_env(env);
  c.validation = o.validate || env.validation;
  c.sync_validation = env.sync_validation;
  const ViewerResult r = run_viewer(c);
  if (!o.render.quiet)
    std::fprintf(stderr, "vsl: %d frames, %d batches in the mean, median preview %.1f ms, median batch %.1f ms\n",
                 r.frames, r.batches, r.median_preview_seconds * 1e3, r.median_batch_seconds * 1e3);
  return validation_status(r.validation_messages);
}

}  // namespace vsl
