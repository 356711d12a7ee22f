// GPU stage times from timestamp queries, summed per stage name.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/handle.h"

namespace vsl {

class Context;

// Seconds from `begin` to `end`, raw timestamps of a queue with
// `valid_bits` valid bits (wrap-safe) and a period of `period_ns` ns.
double timestamp_seconds(uint64_t begin, uint64_t end, uint32_t valid_bits, double period_ns);

class GpuTimer {
 public:
  GpuTimer(Context& ctx, uint32_t capacity = 256);
  // Call inside a command buffer: reset() once at its start, then
  // begin/end around each stage.
  void reset(VkCommandBuffer cb);
  void begin(VkCommandBuffer cb, const std::string& stage);
  void end(VkCommandBuffer cb);
  // After the command buffer completed: (stage, seconds) pairs.
  std::vector<std::pair<std::string, double>> collect();
  bool supported() const { return supported_; }
  // Seconds between two raw timestamps of this queue (wrap-safe).
  double seconds_between(uint64_t begin, uint64_t end) const;

 private:
  Context* ctx_;
  QueryPool pool_;
  uint32_t capacity_;
  uint32_t used_ = 0;
  double period_ns_ = 1.0;
  uint32_t bits_ = 64;
  bool supported_ = false;
  std::vector<std::string> stages_;
};

}  // namespace vsl
