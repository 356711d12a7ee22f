// The shadow passes' layered depth images, kept between passes. On lavapipe
// device memory is fresh host memory, and the first clear that touches it
// page-faults every 4 KiB of it: on a 2-core VM that was half of a small
// scene's shadow-map time (docs/bench.md), which every progressive pass,
// viewer frame and --budget pass paid again. A pass leases an image; when the
// lease ends the image returns to the Context's pool, which keeps the most
// recent one (so memory never peaks above one pass's own).
#pragma once

#include <cstdint>
#include <memory>

#include "gpu/resources.h"

namespace vsl {

class Context;

// A Context is used from one thread (as its command pool and cache are).
struct ShadowMapPool {
  std::unique_ptr<Image2D> free;
};

// Returns the image to its pool (or frees it when the Context is gone).
struct ShadowMapReturn {
  std::weak_ptr<ShadowMapPool> pool;
  void operator()(Image2D* image) const;
};

using ShadowMaps = std::unique_ptr<Image2D, ShadowMapReturn>;

// A D32 2D-array image of resolution^2 texels with at least `layers` layers
// (at most twice as many), usable as a depth attachment and sampled.
ShadowMaps acquire_shadow_maps(Context& ctx, uint32_t resolution, uint32_t layers);

}  // namespace vsl
