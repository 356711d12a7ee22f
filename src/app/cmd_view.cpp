#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/image.h"
#include "gpu/context.h"
#include "scene/builtin.h"
#include "view/viewer.h"

namespace vsl {

int cmd_view(const Options& o) {
  ViewerConfig c;
  c.scene_name = o.scene;
  c.load = [&o]() { return load_for_command(o); };
  c.render = o.render;
  c.exposure = o.exposure;
  c.frames = o.frames;
  c.screenshot = o.screenshot;
  c.camera_path = o.camera_path;
  c.window_shot = o.window_shot;
  c.budget = o.budget;
  c.context = context_options(o);
  if (!o.stats.empty()) check_writable(o.stats);
  const ViewerResult r = run_viewer(c);
  if (!o.stats.empty()) {
    nlohmann::json j;
    j["command"] = "view";
    j["scene"] = o.scene;
    j["frames"] = r.frames;
    j["batches"] = r.batches;
    j["median_preview_seconds"] = r.median_preview_seconds;
    j["median_batch_seconds"] = r.median_batch_seconds;
    j["relative_error"] = r.relative_error;
    j["validation_messages"] = r.validation_messages;
    nlohmann::json conv = nlohmann::json::array();
    for (const auto& p : r.convergence)
      conv.push_back({{"batches", p.batches}, {"seconds", p.seconds}, {"relative_error", p.relative_error}});
    j["convergence"] = conv;
    if (o.budget > 0.0) j["budget"] = {{"seconds", o.budget}, {"chosen", r.budget_choice}};
    write_text_file(o.stats, j.dump(2) + "\n");
  }
  if (!o.render.quiet)
    std::fprintf(stderr,
                 "vsl: %d frames, %d batches in the mean (est. relative error %.2f %%), median preview %.1f ms, "
                 "median batch %.1f ms\n",
                 r.frames, r.batches, r.relative_error * 100.0, r.median_preview_seconds * 1e3,
                 r.median_batch_seconds * 1e3);
  return validation_status(r.validation_messages);
}

}  // namespace vsl
