// The CPU reference path tracer (issue 5): Embree rays, next-event
// estimation with multiple importance sampling (power heuristic), the shared
// BRDF (shaders/shared/brdf.h), and the raster path's camera and pixel
// sampling, so its images compare pixel for pixel with the GPU renders.
// Progressive: one sample per pixel per pass; deterministic for a seed
// whatever the thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "core/image.h"
#include "host/ray_scene.h"
#include "scene/scene.h"

namespace vsl {

struct PathTracerOptions {
  int width = 512;
  int height = 512;
  int spp = 16;               // passes, unless the time limit comes first
  std::uint64_t seed = 1;
  int max_depth = 32;         // bounces; Russian roulette ends most paths long before
  bool indirect_only = false; // only light that reflected at least once before the first hit
  double time_limit = 0.0;    // seconds; 0 = none
  // Stop before a pass that the mean pass so far says would end past the
  // limit, not after the limit (--budget: the run ends within it).
  bool time_limit_fits = false;
  int checkpoint = 0;         // call on_checkpoint every this many passes; 0 = never
  std::function<void(const Image&, int passes)> on_checkpoint;
  std::function<void(int passes, int total)> on_progress;
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to finish after the current pass
  // Subpixel positions: 0 = a new one every pass (the box-filtered pixel);
  // S > 0 = cycle through the raster path's S positions for --spp S (1 =
  // pixel centres), so the reference matches a GPU render pixel for pixel.
  int pixel_positions = 0;
  // A window of the image (--crop), and passes [pass_first, pass_end) of
  // the spp-pass run (--passes; pass_end 0 = spp): each pixel's paths are
  // the whole run's, so windows and ranges join into it.
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // -1: width, height
  int pass_first = 0, pass_end = 0;
};

struct PathTraceResult {
  Image image;  // the window's pixels
  int passes = 0;  // rendered (from pass_first)
  double seconds = 0.0;
  std::uint64_t paths = 0;  // camera paths traced
  std::uint64_t rays = 0;   // Embree queries: path segments plus shadow rays
  int threads = 1;          // worker threads available to TBB
};

PathTraceResult path_trace(const Scene& scene, const RayScene& rays, const PathTracerOptions& options);

}  // namespace vsl
