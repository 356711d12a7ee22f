// vsl lights: the virtual lights of a scene, summarised (docs/method.md 4 and 6).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "host/memory_budget.h"
#include "core/atomic_file.h"
#include "core/image.h"
#include "host/light_tracer.h"
#include "host/radius.h"
#include "host/ray_scene.h"
#include "scene/builtin.h"

namespace vsl {

int cmd_lights(const Options& o) {
  if (!o.json.empty()) check_writable(o.json);
  const Scene scene = load_for_command(o);
  const auto t0 = std::chrono::steady_clock::now();
  const RayScene rays(scene);
  LightTraceOptions lo;
  check_host_memory(o.lights, 0);
  lo.target_lights = o.lights;
  lo.seed = o.render.seed;
  lo.max_depth = light_tracer_depth(o.render.max_depth);
  lo.merge_directional = true;  // as the renderer traces them (render/many_light.cpp)
  LightSet set = trace_lights(rays, scene, lo);
  const auto t1 = std::chrono::steady_clock::now();
  RadiusOptions ro;
  ro.k = o.radius_k;
  ro.scale = o.radius_scale;
  ro.constant = o.radius_constant > 0.0f;
  if (ro.constant) ro.constant_fraction = o.radius_constant;
  const RadiusStats rs = assign_indirect_radii(set.lights, scene, ro);
  const auto t2 = std::chrono::steady_clock::now();
  const double trace_s = std::chrono::duration<double>(t1 - t0).count();
  const double radius_s = std::chrono::duration<double>(t2 - t1).count();

  struct Bounce { std::size_t count = 0; glm::dvec3 power{0.0}; };
  std::map<int, Bounce> by_bounce;
  for (const VirtualLight& l : set.lights) {
    Bounce& b = by_bounce[l.bounce];
    b.count++;
    b.power += glm::dvec3(l.phi);
  }

  std::printf("%s: %zu virtual lights from %llu paths in %.3f s (trace %.3f s, radius %.3f s)\n",
              o.scene.c_str(), set.lights.size(), (unsigned long long)set.paths, trace_s + radius_s, trace_s,
              radius_s);
  std::printf("emitted power  %.6g %.6g %.6g W\n", set.emitted_power.x, set.emitted_power.y, set.emitted_power.z);
  std::printf("bounce  count       power (W, RGB)                  ratio to previous\n");
  glm::dvec3 prev(0.0);
  for (const auto& [bounce, b] : by_bounce) {
    std::printf("%6d  %-10zu  %-9.4g %-9.4g %-9.4g", bounce, b.count, b.power.x, b.power.y, b.power.z);
    if (bounce >= 2 && prev.x > 0.0)
      std::printf("  %.4f %.4f %.4f", b.power.x / prev.x, b.power.y / prev.y, b.power.z / prev.z);
    std::printf("\n");
    prev = b.power;
  }
  std::printf("radius (indirect lights)  min %.4g  median %.4g  max %.4g (%s)\n", rs.min, rs.median, rs.max,
              ro.constant ? "constant" : "k-nearest");

  if (!o.json.empty()) {
    nlohmann::json j;
    j["scene"] = o.scene;
    j["count"] = set.lights.size();
    j["paths"] = set.paths;
    j["seed"] = o.render.seed;
    j["emitted_power"] = {set.emitted_power.x, set.emitted_power.y, set.emitted_power.z};
    nlohmann::json bounces = nlohmann::json::array();
    for (const auto& [bounce, b] : by_bounce)
      bounces.push_back({{"bounce", bounce}, {"count", b.count}, {"power", {b.power.x, b.power.y, b.power.z}}});
    j["by_bounce"] = bounces;
    j["radius"] = {{"min", rs.min}, {"median", rs.median}, {"max", rs.max},
                   {"mode", ro.constant ? "constant" : "knn"}, {"k", ro.k}, {"scale", ro.scale}};
    j["seconds"] = trace_s + radius_s;
    j["seconds_trace"] = trace_s;
    j["seconds_radius"] = radius_s;
    const std::string text = j.dump(2) + "\n";
    AtomicFile f(o.json);
    f.write(text.data(), text.size());
    f.commit();
  }
  return 0;
}

}  // namespace vsl
