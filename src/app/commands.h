// The `vsl` subcommands. Each returns the process exit status; user errors
// arrive as vsl::Error and are printed by main.
#pragma once

#include "app/options.h"

namespace vsl {

int cmd_render(const Options& o);
int cmd_devices(const Options& o);
int cmd_lights(const Options& o);
// Metrics of IMAGE against REFERENCE; 4 if a --fail-above limit is exceeded.
int cmd_compare(const Options& o);

// 0 when the validation layer was quiet, else prints the count and returns 3.
int validation_status(int messages);

}  // namespace vsl
