#include "render/background.h"

#include <tbb/parallel_for.h>

#include "core/sampling.h"
#include "host/ray_scene.h"
#include "scene/camera.h"

namespace vsl {

void add_environment_background(Image& img, const Scene& scene, const RenderSettings& s) {
  if (!scene.environment.present() || s.indirect_only) return;
  add_environment_background(img, scene, RayScene(scene), s);
}

void add_environment_background(Image& img, const Scene& scene, const RayScene& rays, const RenderSettings& s) {
  if (!scene.environment.present() || s.indirect_only) return;
  const Camera cam = active_camera(scene);
  const int spp = std::max(1, s.spp);
  // img is the --crop window of the s.width x s.height image.
  const PixelRect r = crop_rect(s);
  tbb::parallel_for(0, img.height, [&](int ty) {
    for (int tx = 0; tx < img.width; ++tx) {
      const int x = tx + r.x0, y = ty + r.y0;
      glm::vec3 sum(0.0f);
      for (int k = 0; k < spp; ++k) {
        const glm::vec2 j = gbuffer_jitter(s, k);
        glm::vec3 o, d;
        camera_ray(cam, s.width, s.height, float(x) + j.x, float(y) + j.y, o, d);
        Hit hit;
        if (!rays.intersect(o, d, 1e30f, hit)) sum += scene.environment.radiance(d);
      }
      float* p = img.at(tx, ty);
      for (int c = 0; c < 3; ++c) p[c] += sum[c] / float(spp);
    }
  });
}

}  // namespace vsl
