// The host side of shaders/shared/types.h must match std430 on the GPU.
#include <cstddef>

#include "scene/scene.h"
#include "shared/light.h"
#include "shared/types.h"

namespace vsl::shader {

static_assert(sizeof(GpuMaterial) == 208 && offsetof(GpuMaterial, base_tex) == 80);
static_assert(sizeof(GpuLight) == 64 && offsetof(GpuLight, shadow) == 48);
static_assert(sizeof(GpuShadowView) == 16);
static_assert(sizeof(PackedLightEval) == 64);
static_assert(sizeof(GbufferPush) == 80 && offsetof(GbufferPush, material) == 64);
static_assert(sizeof(ShadowPush) == 16);
static_assert(sizeof(ShadePush) == 96 && offsetof(ShadePush, normal_offset) == 56 && offsetof(ShadePush, tiles_x) == 80);
static_assert(sizeof(RowPush) == 80 && offsetof(RowPush, row_count) == 32);
static_assert(sizeof(ShadePush) <= 128, "push constants: 128 bytes on lavapipe");
// The vertex layout the raster pipelines read (render/gbuffer_pass.cpp).
static_assert(sizeof(Vertex) == 72 && offsetof(Vertex, tangent) == 32 && offsetof(Vertex, uv1) == 48 &&
              offsetof(Vertex, color) == 56);

}  // namespace vsl::shader
