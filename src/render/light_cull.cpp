#include "render/light_cull.h"

#include <vector>

#include "gpu/context.h"
#include "render/gbuffer_pass.h"
#include "render/pass_util.h"
#include "shaders/tile_bounds.comp.h"
#include "shaders/tile_cull.comp.h"
#include "shared/config.h"
#include "shared/tile_cull.h"

namespace vsl {

static_assert(TILE_SIZE == CONFIG_PIXEL_GROUP, "a compute shading workgroup is one tile");
static_assert(sizeof(shader::TileBounds) == 80);

namespace {

// The G-buffer's bindings (tile_bounds.comp decodes receivers as the columns do) and the bounds.
std::vector<Kernel::Binding> bounds_bindings() {
  std::vector<Kernel::Binding> b = gbuffer_bindings();
  b.push_back({SHADE_BIND_TILE_BOUNDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});
  return b;
}

std::vector<Kernel::Binding> cull_bindings() {
  return {{SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC},
          {SHADE_BIND_TILE_BOUNDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
          {SHADE_BIND_TILE_MASKS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
          {SHADE_BIND_TILE_COUNTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}};
}

}  // namespace

void TileCull::precompile(Context& ctx, Specialization* spec) {
  Kernel::precompile(ctx, spv_tile_bounds_comp, sizeof(spv_tile_bounds_comp), bounds_bindings(),
                     uint32_t(sizeof(shader::ShadePush)), spec);
  Kernel::precompile(ctx, spv_tile_cull_comp, sizeof(spv_tile_cull_comp), cull_bindings(),
                     uint32_t(sizeof(shader::ShadePush)), spec);
}

TileCull::TileCull(Context& ctx, const GbufferPass& gbuffer, VkBuffer materials, uint32_t width, uint32_t height,
                   uint32_t window_lights, VkBuffer lights, Specialization* spec)
    : tiles_x_((width + TILE_SIZE - 1) / TILE_SIZE),
      tiles_y_((height + TILE_SIZE - 1) / TILE_SIZE),
      bounds_(ctx, std::size_t(tiles_x_) * tiles_y_ * sizeof(shader::TileBounds), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
              false),
      // Two words per 32 lights: those kept, and those of them shaded cone-only.
      masks_(ctx, std::size_t(tiles_x_) * tiles_y_ * 2 * ((window_lights + 31) / 32) * 4,
             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false),
      counts_(ctx, std::size_t(tiles_x_) * tiles_y_ * kCounts * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true),
      bounds_kernel_(ctx, spv_tile_bounds_comp, sizeof(spv_tile_bounds_comp), bounds_bindings(),
                     uint32_t(sizeof(shader::ShadePush)), spec),
      cull_kernel_(ctx, spv_tile_cull_comp, sizeof(spv_tile_cull_comp), cull_bindings(),
                   uint32_t(sizeof(shader::ShadePush)), spec) {
  {
    DescriptorWriter w = bounds_kernel_.writer();
    write_gbuffer(w, gbuffer, materials);
    w.buffer(SHADE_BIND_TILE_BOUNDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bounds_.handle()).flush(ctx);
  }
  cull_kernel_.writer()
      .buffer(SHADE_BIND_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, lights,
              VkDeviceSize(window_lights) * sizeof(shader::VslLight))
      .buffer(SHADE_BIND_TILE_BOUNDS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, bounds_.handle())
      .buffer(SHADE_BIND_TILE_MASKS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, masks_.handle())
      .buffer(SHADE_BIND_TILE_COUNTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, counts_.handle())
      .flush(ctx);
  const std::vector<uint32_t> zero(std::size_t(tiles_x_) * tiles_y_ * kCounts, 0u);
  counts_.write(zero.data(), zero.size() * 4);
}

std::uint64_t TileCull::count(int which) const {
  // Read after the submissions have completed (coherent memory).
  const auto* c = static_cast<const uint32_t*>(counts_.mapped());
  const std::size_t n = std::size_t(tiles_x_) * tiles_y_ * kCounts;
  std::uint64_t sum = 0;
  for (std::size_t i = std::size_t(which); i < n; i += kCounts) sum += c[i];
  return sum;
}

std::uint64_t TileCull::pairs_kept() const { return count(0); }
std::uint64_t TileCull::pairs() const { return count(1); }
std::uint64_t TileCull::pairs_cone_only() const { return count(2); }

void TileCull::record(VkCommandBuffer cb, const shader::ShadePush& push, uint32_t lights_offset, bool enabled,
                      bool bound) const {
  shader::ShadePush p = push;
  p.light_cull = enabled ? 1u : 0u;
  const uint32_t t0x = p.origin_x / TILE_SIZE, t0y = p.origin_y / TILE_SIZE;
  const uint32_t t1x = (p.origin_x + p.area_w + TILE_SIZE - 1) / TILE_SIZE;
  const uint32_t t1y = (p.origin_y + p.area_h + TILE_SIZE - 1) / TILE_SIZE;
  // The last batch's shading has read the masks (an execution dependency suffices).
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 0, nullptr);
  if (bound) {
    bounds_kernel_.dispatch(cb, &p, t1x - t0x, t1y - t0y);
    memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  }
  const uint32_t tiles = (t1x - t0x) * (t1y - t0y);
  const std::vector<uint32_t> offsets{lights_offset};
  cull_kernel_.dispatch(cb, &p, offsets, (tiles + CONFIG_ITEM_GROUP - 1) / CONFIG_ITEM_GROUP);
  memory_barrier(cb, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                 VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
}

}  // namespace vsl
