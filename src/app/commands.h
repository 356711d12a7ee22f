// The `vsl` subcommands. Each returns the process exit status; user errors
// arrive as vsl::Error and are printed by main.
#pragma once

#include "app/options.h"
#include "gpu/context.h"
#include "scene/scene.h"

namespace vsl {

int cmd_render(const Options& o);
int cmd_view(const Options& o);
int cmd_bench(const Options& o);
int cmd_devices(const Options& o);
int cmd_lights(const Options& o);
// Metrics of IMAGE against REFERENCE; 4 if a --fail-above limit is exceeded.
int cmd_compare(const Options& o);
// Joins the tiles and pass ranges of one render (core/image_merge.h).
int cmd_merge(const Options& o);

// The Vulkan context every command asks for: --device, and validation from
// --validate or VSL_VALIDATION (1, or sync).
ContextOptions context_options(const Options& o);

// --look-at / --fov replace the scene's first camera.
void apply_camera_flags(const Options& o, Scene& scene);

// Loads SCENE for a command: the scene, its camera flags applied, and its
// warnings (what it asks for that vsl does not model) on stderr, one line
// each, "vsl: warning: <path>: <object>: <what>".
Scene load_for_command(const Options& o);

// 0 when the validation layer was quiet, else prints the count and returns 3.
int validation_status(int messages);

}  // namespace vsl
