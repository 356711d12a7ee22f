#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "scene/builtin.h"
#include "scene/camera.h"
#include "scene/subdivide.h"
#include "core/error.h"
#include "host/memory_budget.h"

namespace vsl {

void apply_camera_flags(const Options& o, Scene& scene) {
  if (!o.look_at && o.fov_degrees <= 0.0f) return;
  Camera cam = active_camera(scene);
  if (o.look_at) {
    const auto& v = *o.look_at;
    const Camera old = cam;
    cam = look_at_camera({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}, cam.yfov);
    cam.znear = old.znear, cam.zfar = old.zfar;
  }
  if (o.fov_degrees > 0.0f) cam.yfov = float(double(o.fov_degrees) * M_PI / 180.0);
  cam.from_file = false;
  if (scene.cameras.empty()) scene.cameras.push_back(cam);
  else scene.cameras[0] = cam;
}

Scene load_for_command(const Options& o) {
  Scene s = load_scene(o.scene);
  if (o.subdivide > 0) {
    // About 300 bytes per triangle at the peak: the scene, the BVH, the GPU
    // scene's buffers and the shadow clusters' sorted copy.
    const std::uint64_t need = std::uint64_t(o.subdivide) * 300, have = physical_memory_bytes();
    if (have > 0 && need > have / 10 * 8)
      fail("--subdivide ", o.subdivide, ": about ", need >> 30, " GiB for the triangles, over 80% of this machine's ",
           have >> 30, " GiB");
    subdivide(s, o.subdivide);
  }
  apply_camera_flags(o, s);
  for (const std::string& w : s.warnings) std::fprintf(stderr, "vsl: warning: %s\n", w.c_str());
  if (!o.env.empty()) {
    s.environment = Environment::from_file(o.env, o.env_rotate_degrees * 3.14159265f / 180.0f);
  } else if (o.sky) {
    s.environment = Environment::uniform(glm::vec3((*o.sky)[0], (*o.sky)[1], (*o.sky)[2]));
  } else if (!s.has_light()) {
    s.environment = Environment::uniform(glm::vec3(1.0f));
    std::fprintf(stderr, "vsl: note: %s has no light: lit by a uniform white sky (radiance 1); "
                         "choose with --sky R,G,B or --env FILE\n", o.scene.c_str());
  }
  return s;
}

}  // namespace vsl
