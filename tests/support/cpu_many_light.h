// The many-light sum on the CPU with ray-traced visibility (host/gather.h),
// over the same receivers the GPU's G-buffer holds (pixel centres) and with
// the same sample streams: an image the GPU renderer must reproduce but for
// its shadow maps, and, for VPLs, an unbiased estimator to hold against the
// path tracer without any shadow-map bias in between.
#pragma once

#include <tbb/parallel_for.h>

#include "core/image.h"
#include "host/gather.h"
#include "host/pack_light.h"
#include "scene/surface_material.h"
#include "render/settings.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace vsl::test {

inline float scene_magnitude(const Scene& scene) {
  float m = 1e-6f;
  for (const Vertex& v : scene.vertices)
    m = std::max({m, std::abs(v.position.x), std::abs(v.position.y), std::abs(v.position.z)});
  return m;
}

inline Image cpu_many_light(const Scene& scene, const RayScene& rays, const std::vector<shader::VslLight>& lights,
                            Method method, int width, int height, std::uint32_t seed, bool indirect_only = false,
                            bool crease = RenderSettings{}.vsl_crease) {
  const Camera cam = active_camera(scene);
  const float magnitude = scene_magnitude(scene);
  Image img(width, height);
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      glm::vec3 o, d;
      camera_ray(cam, width, height, x + 0.5f, y + 0.5f, o, d);
      Hit hit;
      if (!rays.intersect(o, d, 1e30f, hit)) {  // the environment seen directly
        const glm::vec3 e = indirect_only ? glm::vec3(0.0f) : scene.environment.radiance(d);
        float* p = img.at(x, y);
        p[0] = e.x, p[1] = e.y, p[2] = e.z, p[3] = 1.0f;
        continue;
      }
      const SurfacePoint sp = surface_at(scene, hit, d);
      if (sp.material < 0) continue;
      const Material& m = scene.materials[std::size_t(sp.material)];
      glm::dvec3 c(0.0);
      if (!indirect_only && (sp.front || m.double_sided)) c += glm::dvec3(emission_at(scene, m, attributes_of(sp, sp.ns)));
      const shader::Receiver r = make_receiver(scene, sp, -d);
      GatherOptions g;
      g.method = method;
      g.seed = seed;
      g.indirect_only = indirect_only;
      g.crease = crease;
      c += gather(rays, lights, r, sp.ng, std::uint32_t(y * width + x), g, magnitude);
      float* p = img.at(x, y);
      p[0] = float(c.x), p[1] = float(c.y), p[2] = float(c.z), p[3] = 1.0f;
    }
  });
  return img;
}

}  // namespace vsl::test
