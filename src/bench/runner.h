// `vsl bench`: Google Benchmark over the renderer's stages on one Vulkan
// context, with the calibration kernel measured first.
#pragma once

#include <string>

#include "gpu/context.h"

namespace vsl {

struct BenchOptions {
  bool quick = false;
  std::string json;    // Google Benchmark JSON, written atomically
  std::string filter;  // a regex over case names ("" = all)
  int repetitions = 1;
  bool list = false;   // print the case names and exit
  ContextOptions context;  // device and validation
};

// Returns the Vulkan context's validation-message count.
int run_bench(const BenchOptions& options);

}  // namespace vsl
