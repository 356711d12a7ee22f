// The MRCS rows: the host's (ray-traced visibility) and the GPU's (a cube
// map per row) are one definition, and the host's row sum is the CPU gather.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/sampling.h"
#include "gpu/timer.h"
#include "host/gather.h"
#include "host/pack_light.h"
#include "render/gbuffer_pass.h"
#include "render/many_light.h"
#include "render/rows.h"
#include "render/scene_gpu.h"
#include "scene/builtin.h"
#include "scene/camera.h"
#include "support/cpu_many_light.h"
#include "support/gpu.h"

namespace vsl {
namespace {

RenderSettings rows_settings() {
  RenderSettings s;
  s.quiet = true;
  s.width = s.height = 48;
  s.lights = 1500;
  s.rows = 40;
  s.light_shadow_resolution = 128;
  return s;
}

glm::dvec3 row_sum(const ReducedMatrix& m, std::uint32_t i) {
  glm::dvec3 sum(0.0);
  for (std::uint32_t j = 0; j < m.cols; ++j) sum += glm::dvec3(m.rgb[std::size_t(i) * m.cols + j]);
  return sum;
}

// Each host row is the gather at its pixel's surface point (pixel centre at
// one sample per pixel), light by light with the same streams.
TEST(Rows, HostRowSumIsTheGather) {
  const Scene scene = load_scene("cornell-glossy");
  const RenderSettings s = rows_settings();
  const RayScene rays(scene);
  const auto lights = make_virtual_lights(rays, scene, s);
  const auto pix = row_pixels(s.rows, s.width, s.height, s.cluster_seed);
  const ReducedMatrix m = rows_on_host(scene, rays, lights, pix, s);
  ASSERT_EQ(m.rows, pix.size());
  ASSERT_EQ(m.cols, lights.size());
  const Camera cam = active_camera(scene);
  const float magnitude = test::scene_magnitude(scene);
  int lit = 0;
  for (std::uint32_t i = 0; i < m.rows; ++i) {
    glm::vec3 o, d;
    camera_ray(cam, s.width, s.height, pix[i].x + 0.5f, pix[i].y + 0.5f, o, d);
    Hit hit;
    if (!rays.intersect(o, d, 1e30f, hit)) {  // no surface: a row of zeros
      EXPECT_EQ(row_sum(m, i), glm::dvec3(0.0)) << "row " << i;
      continue;
    }
    const SurfacePoint sp = surface_at(scene, hit, d);
    GatherOptions g;
    g.seed = std::uint32_t(s.seed);
    const glm::dvec3 want = gather(rays, lights, make_receiver(scene, sp, -d), sp.ng,
                                   pix[i].y * std::uint32_t(s.width) + pix[i].x, g, magnitude);
    const glm::dvec3 got = row_sum(m, i);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-4 * want[c] + 1e-9) << "row " << i;
    lit += want.x > 0.0;
  }
  EXPECT_GT(lit, int(m.rows) / 2);
}

// The GPU's rows see the same lights through shadow maps: per-row sums
// agree within the maps' visibility error, and the whole matrix closely.
TEST(Rows, HostAndGpuRowsAgree) {
  for (const char* name : {"cornell-glossy", "tableau"}) {
    const Scene scene = load_scene(name);
    const RenderSettings s = rows_settings();
    const RayScene rays(scene);
    const auto lights = make_virtual_lights(rays, scene, s);
    const auto pix = row_pixels(s.rows, s.width, s.height, s.cluster_seed);
    const ReducedMatrix host = rows_on_host(scene, rays, lights, pix, s);
    auto ctx = test::make_test_context();
    SceneGpu gpu_scene(*ctx, scene);
    GbufferPass gbuffer(*ctx, gpu_scene, uint32_t(s.width), uint32_t(s.height));
    GpuTimer timer(*ctx);
    Buffer buf(*ctx, lights.size() * sizeof(shader::VslLight), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
    buf.write(lights.data(), lights.size() * sizeof(shader::VslLight));
    RenderStats st;
    const ReducedMatrix gpu =
        rows_on_gpu(*ctx, scene, gpu_scene, gbuffer, timer, buf.handle(), uint32_t(lights.size()), pix, s, st);
    ASSERT_EQ(gpu.rows, host.rows);
    ASSERT_EQ(gpu.cols, host.cols);
    double total_h = 0.0, total_g = 0.0, entries_differ = 0.0;
    int rows_off = 0;
    for (std::uint32_t i = 0; i < host.rows; ++i) {
      const double h = row_sum(host, i).y, g = row_sum(gpu, i).y;
      total_h += h, total_g += g;
      if (std::abs(h - g) > 0.1 * std::max(h, g)) ++rows_off;
      for (std::uint32_t j = 0; j < host.cols; ++j)
        entries_differ += (host.rgb[std::size_t(i) * host.cols + j].y > 0.0f) !=
                          (gpu.rgb[std::size_t(i) * host.cols + j].y > 0.0f);
    }
    ASSERT_GT(total_h, 0.0) << name;
    std::printf("%s: gpu/host %.4f, rows off by 10%%: %d of %u, visibility differs for %.4f of the entries\n", name,
                total_g / total_h, rows_off, host.rows, entries_differ / (double(host.rows) * host.cols));
    EXPECT_NEAR(total_g / total_h, 1.0, 0.05) << name;
    EXPECT_LE(rows_off, int(host.rows) / 10) << name;
    // Visibility decided differently for few (row, light) pairs.
    EXPECT_LT(entries_differ / (double(host.rows) * host.cols), 0.03) << name;
    EXPECT_EQ(ctx->validation_messages(), 0);
  }
}

}  // namespace
}  // namespace vsl
