#include "render/rows.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/progress.h"
#include "core/random.h"
#include "core/sampling.h"
#include "host/gather.h"
#include "host/pack_light.h"
#include "scene/camera.h"
#include "shared/contribution.h"

namespace vsl {

std::vector<glm::uvec2> row_pixels(int rows, int W, int H, std::uint64_t seed) {
  const double aspect = double(W) / H;
  int gx = std::max(1, int(std::lround(std::sqrt(rows * aspect))));
  int gy = std::max(1, (rows + gx - 1) / gx);
  std::vector<glm::uvec2> out;
  Pcg32 rng(seed, 0x524f5753);
  for (int by = 0; by < gy; ++by)
    for (int bx = 0; bx < gx; ++bx) {
      if (int(out.size()) >= rows) break;
      const int x0 = bx * W / gx, x1 = std::max(x0 + 1, (bx + 1) * W / gx);
      const int y0 = by * H / gy, y1 = std::max(y0 + 1, (by + 1) * H / gy);
      const int x = std::min(W - 1, x0 + int(rng.uniform() * (x1 - x0)));
      const int y = std::min(H - 1, y0 + int(rng.uniform() * (y1 - y0)));
      out.push_back(glm::uvec2(uint32_t(x), uint32_t(y)));
    }
  return out;
}

ReducedMatrix rows_on_host(const Scene& scene, const RayScene& rays, const std::vector<shader::VslLight>& lights,
                           const std::vector<glm::uvec2>& pixels, const RenderSettings& s) {
  ReducedMatrix m;
  m.rows = uint32_t(pixels.size());
  m.cols = uint32_t(lights.size());
  m.rgb.assign(std::size_t(m.rows) * m.cols, glm::vec3(0.0f));
  const Camera cam = active_camera(scene);
  const glm::vec2 jitter = gbuffer_jitter(s, 0);
  const float magnitude = std::max({1e-6f, glm::length(scene.bounds.lo), glm::length(scene.bounds.hi)});
  const int method = int(s.method);
  const uint32_t seed = uint32_t(s.seed);
  // Blocks of (row, lights) pairs, so that a few rows still use every core.
  const uint32_t light_block = 512;
  const std::size_t blocks_per_row = (m.cols + light_block - 1) / light_block;
  std::vector<shader::Receiver> receivers(m.rows);
  std::vector<shader::LobeSampler> lobes(m.rows);  // each row's receiver_lobe, once
  std::vector<glm::vec3> normals(m.rows);
  std::vector<char> hit_any(m.rows, 0);
  tbb::parallel_for(uint32_t(0), m.rows, [&](uint32_t i) {
    glm::vec3 o, d;
    camera_ray(cam, s.width, s.height, float(pixels[i].x) + jitter.x, float(pixels[i].y) + jitter.y, o, d);
    Hit hit;
    if (!rays.intersect(o, d, 1e30f, hit)) return;
    const SurfacePoint sp = surface_at(scene, hit, d);
    if (sp.material < 0) return;
    receivers[i] = make_receiver(scene, sp, -d);
    lobes[i] = shader::receiver_lobe(receivers[i]);
    normals[i] = sp.ng;
    hit_any[i] = 1;
  });
  // Each light's BRDF and frame once, not once per row.
  std::vector<shader::LightEval> evals(lights.size());
  tbb::parallel_for(std::size_t(0), lights.size(), [&](std::size_t j) { evals[j] = shader::light_eval(lights[j]); });
  Progress progress("render: rows", long(m.rows), s.quiet);
  const uint32_t rows_per_step = 16;  // progress between steps (Progress is not thread-safe)
  for (uint32_t first = 0; first < m.rows; first += rows_per_step) {
    const uint32_t last = std::min(m.rows, first + rows_per_step);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(std::size_t(first) * blocks_per_row,
                                                      std::size_t(last) * blocks_per_row, 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t b = range.begin(); b < range.end(); ++b) {
        const uint32_t i = uint32_t(b / blocks_per_row);
        if (!hit_any[i]) continue;
        const uint32_t j0 = uint32_t(b % blocks_per_row) * light_block, j1 = std::min(m.cols, j0 + light_block);
        const uint32_t pixel = pixels[i].y * uint32_t(s.width) + pixels[i].x;
        glm::vec3* row = &m.rgb[std::size_t(i) * m.cols];
        for (uint32_t j = j0; j < j1; ++j) {
          // The shadow ray first: it costs a few percent of the integral,
          // which an occluded light then skips.
          if (!light_visible(rays, receivers[i].x, normals[i], lights[j], magnitude)) continue;
          const glm::vec3 c = shader::light_contribution(receivers[i], lobes[i], evals[j],
                                                         shader::light_stream(pixel, j, seed), method, s.clamp,
                                                         s.vsl_samples, s.vsl_crease, false);
          if (c.x > 0.0f || c.y > 0.0f || c.z > 0.0f) row[j] = c;
        }
      }
    });
    progress.update(long(last));
  }
  progress.finish();
  return m;
}

}  // namespace vsl
