// Per-tile light culling for the columns pass (shaders/shared/tile_cull.h):
// a pass bounding each screen tile's receivers from the G-buffer, then per
// batch a pass writing, per tile, a bit for each light its receivers may
// take light from, and a bit for each of those that all of them shade by the
// VSL's cone-only path. The shading pass loops over the set bits only
// (shaders/columns.glsl), the cone-only ones by leaner code, which leaves
// every sum as it was up to rounding: a rejected pair is one that every
// pixel of the tile would have skipped or got zero from, and a cone-only
// pair takes the path it would have taken anyway.
#pragma once

#include <cstdint>

#include "gpu/kernel.h"
#include "gpu/resources.h"
#include "shared/types.h"

namespace vsl {

class Context;
class GbufferPass;

class TileCull {
 public:
  // lights: the batch lights' uniform buffer, read through a dynamic window
  // of window_lights records; spec: the shading pass's constants (METHOD,
  // COLUMN_WINDOW).
  // materials: the scene's material table, which the G-buffer's decoding reads.
  TileCull(Context& ctx, const GbufferPass& gbuffer, VkBuffer materials, uint32_t width, uint32_t height,
           uint32_t window_lights, VkBuffer lights, Specialization* spec);

  // Builds the two passes' pipelines into the Context's cache (for another
  // thread, ahead of the columns).
  static void precompile(Context& ctx, Specialization* spec);

  // Tiles per image row, for ShadePush::tiles_x.
  uint32_t tiles_x() const { return tiles_x_; }
  const Buffer& masks() const { return masks_; }
  // Over every record so far: (tile, light) pairs kept, of those whose tile
  // has receivers.
  std::uint64_t pairs_kept() const;
  std::uint64_t pairs() const;
  // Of those kept, the pairs shaded by the cone-only loop.
  std::uint64_t pairs_cone_only() const;

  // The passes for the batch and --crop window in `push` (first_light
  // relative to the window at lights_offset bytes), then a barrier to the
  // shading pass: the tiles' bounds when bound (the G-buffer is new), then
  // the masks. enabled = false sets every bit.
  void record(VkCommandBuffer cb, const shader::ShadePush& push, uint32_t lights_offset, bool enabled,
              bool bound) const;

 private:
  static constexpr std::size_t kCounts = 3;  // per tile: kept, all, cone-only (tile_cull.comp)
  uint32_t tiles_x_ = 0, tiles_y_ = 0;
  Buffer bounds_, masks_, counts_;
  std::uint64_t count(int which) const;
  Kernel bounds_kernel_, cull_kernel_;
};

}  // namespace vsl
