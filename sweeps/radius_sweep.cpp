// Chooses the VSL radius defaults by measurement (docs/method.md section 4).
//
// At P camera-visible points of a scene, the indirect radiance from N VSLs
// with radius s * (distance to the k-th nearest light) is compared with a
// reference: the mean of R independent unclamped-VPL estimates (unbiased,
// with R * N lights in all). The reference's own noise adds the same amount
// to every configuration's expected error, so the ranking of (k, s) stands.
// Prints relMSE, (x - r)^2 / (r^2 + 0.01) averaged over points and RGB, per
// configuration, and writes a CSV.
//
//   vsl-radius-sweep [SCENE] [--lights N] [--points P] [--ref-sets R] [--csv FILE]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "core/random.h"
#include "host/gather.h"
#include "host/light_tracer.h"
#include "host/pack_light.h"
#include "host/radius.h"
#include "host/ray_scene.h"
#include "scene/texture_lookup.h"
#include "scene/camera.h"
#include "scene/builtin.h"
#include "shared/vsl.h"
#include "sweep_args.h"

using namespace vsl;

namespace {

struct Point {
  shader::Receiver r;
  glm::vec3 ng;
};

std::vector<Point> camera_points(const Scene& scene, const RayScene& rays, int count, std::uint64_t seed) {
  const Camera& cam = scene.cameras.empty() ? default_camera(scene.bounds) : scene.cameras[0];
  std::vector<Point> pts;
  Pcg32 rng(seed, 77);
  const int W = 256, H = 256;
  for (int tries = 0; int(pts.size()) < count && tries < 100 * count; ++tries) {
    const float px = W * rng.uniform(), py = H * rng.uniform();
    glm::vec3 o, d;
    camera_ray(cam, W, H, px, py, o, d);
    Hit hit;
    if (!rays.intersect(o, d, 1e30f, hit)) continue;
    const SurfacePoint sp = surface_at(scene, hit, d);
    if (sp.material < 0 || scene.materials[std::size_t(sp.material)].emissive()) continue;
    pts.push_back({make_receiver(scene, sp, -d), sp.ng});
  }
  return pts;
}

std::vector<shader::VslLight> packed(const std::vector<VirtualLight>& lights, const Scene& scene) {
  std::vector<shader::VslLight> out;
  out.reserve(lights.size());
  for (const VirtualLight& l : lights) out.push_back(pack_light(l, scene));
  return out;
}

double rel_mse(const std::vector<glm::dvec3>& x, const std::vector<glm::dvec3>& ref) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int c = 0; c < 3; ++c) s += (x[i][c] - ref[i][c]) * (x[i][c] - ref[i][c]) / (ref[i][c] * ref[i][c] + 0.01);
  return s / (3.0 * double(x.size()));
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cornell-glossy", csv = "radius_sweep.csv";
    int n = 10000, points = 256, ref_sets = 24;
    for (sweep::Args args(argc, argv); args.next();) {
      const std::string& a = args.arg();
      if (a == "--lights") n = int(args.integer(1, 100000000));
      else if (a == "--points") points = int(args.integer(1, 100000000));
      else if (a == "--ref-sets") ref_sets = int(args.integer(1, 100000));
      else if (a == "--csv") csv = args.value();
      else if (args.positional()) scene_name = a;
      else args.unknown();
    }
    const Scene scene = load_scene(scene_name);
    const RayScene rays(scene);
    const float mag = std::max(glm::length(scene.bounds.lo), glm::length(scene.bounds.hi));
    const std::vector<Point> pts = camera_points(scene, rays, points, 5);
    const auto t0 = std::chrono::steady_clock::now();

    // Reference: the mean of ref_sets independent unclamped-VPL estimates.
    std::vector<glm::dvec3> ref(pts.size(), glm::dvec3(0.0));
    for (int s = 0; s < ref_sets; ++s) {
      LightTraceOptions lo;
      lo.target_lights = std::uint64_t(n);
      lo.seed = 1000 + std::uint64_t(s);
      const auto lights = packed(trace_lights(rays, scene, lo).lights, scene);
      GatherOptions g;
      g.method = Method::Vpl;
      g.indirect_only = true;
      tbb::parallel_for(std::size_t(0), pts.size(), [&](std::size_t i) {
        ref[i] += gather(rays, lights, pts[i].r, pts[i].ng, uint32_t(i), g, mag) / double(ref_sets);
      });
      std::fprintf(stderr, "reference set %d/%d\n", s + 1, ref_sets);
    }

    const int ks[] = {5, 10, 20, 40};
    const float scales[] = {0.5f, 1.0f, 2.0f};
    const int seeds = 3;
    FILE* out = std::fopen(csv.c_str(), "w");
    if (!out) fail(csv, ": cannot write");
    std::fprintf(out, "k,scale,seed,relmse\n");
    std::printf("scene %s, %d lights, %zu points, reference %d x %d VPLs\n", scene_name.c_str(), n, pts.size(),
                ref_sets, n);
    std::printf("   k  scale   relMSE (mean of %d seeds)\n", seeds);
    double best = 1e300;
    int best_k = 0;
    float best_s = 0.0f;
    std::vector<std::vector<VirtualLight>> sets;
    for (int seed = 1; seed <= seeds; ++seed) {
      LightTraceOptions lo;
      lo.target_lights = std::uint64_t(n);
      lo.seed = std::uint64_t(seed);
      sets.push_back(trace_lights(rays, scene, lo).lights);
    }
    for (int k : ks)
      for (float sc : scales) {
        double sum = 0.0;
        for (int seed = 1; seed <= seeds; ++seed) {
          std::vector<VirtualLight> lights = sets[std::size_t(seed - 1)];
          RadiusOptions ro;
          ro.k = k;
          ro.scale = sc;
          assign_indirect_radii(lights, scene, ro);
          const auto pk = packed(lights, scene);
          GatherOptions g;
          g.method = Method::Vsl;
          g.indirect_only = true;
          g.seed = uint32_t(seed);
          std::vector<glm::dvec3> est(pts.size());
          tbb::parallel_for(std::size_t(0), pts.size(), [&](std::size_t i) {
            est[i] = gather(rays, pk, pts[i].r, pts[i].ng, uint32_t(i), g, mag);
          });
          const double e = rel_mse(est, ref);
          std::fprintf(out, "%d,%g,%d,%.6g\n", k, sc, seed, e);
          sum += e;
        }
        const double mean = sum / seeds;
        std::printf("%4d  %5.2f   %.5f\n", k, sc, mean);
        if (mean < best) { best = mean; best_k = k; best_s = sc; }
      }
    std::fclose(out);
    std::printf("best: k %d, scale %.2f (relMSE %.5f); %.1f s\n", best_k, best_s, best,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "vsl-radius-sweep: error: %s\n", e.what());
    return 1;
  }
}
