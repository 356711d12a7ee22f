// The estimators against converged ground truth (issue 12): on one scene,
// the energy and relMSE of the path tracer, brute-force unclamped VPLs,
// brute-force VSLs (with and without the crease normalisation) and the
// default MRCS VSL render, against a converged path-traced reference, over
// the whole image and over its crease pixels (surface points with other
// geometry within 5% of the scene's radius, where the VSL's blur loses most).
//
//   vsl-consistency SCENE [--res N] [--ref-spp N] [--lights N] [--exposure EV] [--out DIR]
// writes DIR/consistency-SCENE.csv and DIR/SCENE-METHOD.exr and .png (the
// PNG at EV stops), and caches the
// reference as DIR/reference-SCENE-RES-SPP-REVISION.exr (a new build of the
// renderer computes it anew).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"
#include "core/metrics.h"
#include "core/random.h"
#include "gpu/context.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "scene/camera.h"
#include "vsl_version.h"
#include "sweep_args.h"

using namespace vsl;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Image path_traced(const Scene& scene, const RayScene& rays, int res, int spp, std::uint64_t seed) {
  PathTracerOptions po;
  po.width = po.height = res;
  po.spp = spp;
  po.seed = seed;
  po.pixel_positions = 1;  // pixel centres, as the GPU renders sample them
  return path_trace(scene, rays, po).image;
}

// Pixels whose surface point has other geometry within `reach`: 32 probe
// rays over the hemisphere about the normal that the camera sees.
std::vector<bool> crease_pixels(const Scene& scene, const RayScene& rays, int res, float reach) {
  const Camera cam = active_camera(scene);
  std::vector<bool> out(std::size_t(res) * res, false);
  Pcg32 rng(7, 11);
  for (int y = 0; y < res; ++y)
    for (int x = 0; x < res; ++x) {
      glm::vec3 o, d;
      camera_ray(cam, res, res, x + 0.5f, y + 0.5f, o, d);
      Hit hit;
      if (!rays.intersect(o, d, 1e30f, hit)) continue;
      const SurfacePoint sp = surface_at(scene, hit, d);
      const glm::vec3 origin = offset_ray_origin(sp.p, sp.ng, sp.magnitude);
      glm::vec3 t = glm::normalize(glm::abs(sp.ng.x) < 0.9f ? glm::cross(sp.ng, glm::vec3(1, 0, 0))
                                                             : glm::cross(sp.ng, glm::vec3(0, 1, 0)));
      const glm::vec3 b = glm::cross(sp.ng, t);
      for (int k = 0; k < 32 && !out[std::size_t(y) * res + x]; ++k) {
        const float u = rng.uniform(), v = rng.uniform();
        const float r = std::sqrt(u), phi = 6.2831853f * v;
        const glm::vec3 w = t * (r * std::cos(phi)) + b * (r * std::sin(phi)) + sp.ng * std::sqrt(1.0f - u);
        if (rays.occluded(origin, w, reach)) out[std::size_t(y) * res + x] = true;
      }
    }
  return out;
}

// Mean luminance over the masked pixels (all when mask is empty).
double luminance_over(const Image& img, const std::vector<bool>& mask) {
  double s = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i) {
    if (!mask.empty() && !mask[i]) continue;
    const float* p = img.rgba.data() + 4 * i;
    s += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
    ++n;
  }
  return n ? s / double(n) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string scene_name = "cornell-glossy", out_dir = "consistency";
    int res = 128, ref_spp = 4096;
    std::uint64_t lights = 10000;
    float exposure = 0.0f;
    for (sweep::Args args(argc, argv); args.next();) {
      const std::string& a = args.arg();
      if (a == "--res") res = int(args.integer(8, 8192));
      else if (a == "--ref-spp") ref_spp = int(args.integer(1, 1 << 24));
      else if (a == "--lights") lights = std::uint64_t(args.integer(1, 100000000));
      else if (a == "--out") out_dir = args.value();
      else if (a == "--exposure") exposure = float(args.real(-30.0, 30.0));
      else if (args.positional()) scene_name = a;
      else args.unknown();
    }
    fs::create_directories(out_dir);
    const Scene scene = load_scene(scene_name);
    const RayScene rays(scene);
    const std::string stem = fs::path(scene_name).stem().string();

    const std::string ref_path = cat(out_dir, "/reference-", stem, "-", res, "-", ref_spp, "-", VSL_GIT_REVISION, ".exr");
    Image ref;
    if (fs::exists(ref_path)) {
      ref = read_exr(ref_path);
      std::fprintf(stderr, "%s: reference %s (cached)\n", stem.c_str(), ref_path.c_str());
    } else {
      const auto t = Clock::now();
      std::fprintf(stderr, "%s: reference: path tracing %d passes at %dx%d...\n", stem.c_str(), ref_spp, res, res);
      ref = path_traced(scene, rays, res, ref_spp, 987654321);
      write_exr(ref_path, ref, {{"vsl:scene", scene_name}, {"vsl:passes", std::to_string(ref_spp)}});
      std::fprintf(stderr, "%s: reference: %.1f s\n", stem.c_str(), since(t));
    }
    const std::vector<bool> crease = crease_pixels(scene, rays, res, 0.05f * scene.bounds.radius());
    std::size_t crease_count = 0;
    for (bool c : crease) crease_count += c;
    const double ref_all = luminance_over(ref, {}), ref_crease = luminance_over(ref, crease);

    std::string csv = "scene,method,label,lights,seconds,relmse,energy,crease_energy,crease_fraction,device\n";
    ContextOptions co;
    co.quiet = true;
    Context ctx(co);
    auto report = [&](const std::string& method, const std::string& label, const Image& img, double seconds) {
      const Metrics m = compare_images(img, ref, 0.01);
      const double e = luminance_over(img, {}) / std::max(ref_all, 1e-30);
      const double ec = luminance_over(img, crease) / std::max(ref_crease, 1e-30);
      std::fprintf(stderr, "%s: %-14s %-32s %7.1f s  relMSE %.5f  energy %.3f  creases %.3f\n", stem.c_str(),
                   method.c_str(), label.c_str(), seconds, m.relmse, e, ec);
      csv += cat(stem, ",", method, ",\"", label, "\",", lights, ",", seconds, ",", m.relmse, ",", e, ",", ec, ",",
                 double(crease_count) / double(crease.size()), ",\"", ctx.device_name(), "\"\n");
      write_exr(cat(out_dir, "/", stem, "-", method, ".exr"), img);
      write_png(cat(out_dir, "/", stem, "-", method, ".png"), img, exposure);
    };
    write_exr(cat(out_dir, "/", stem, "-reference.exr"), ref);
    write_png(cat(out_dir, "/", stem, "-reference.png"), ref, exposure);
    {
      const auto t = Clock::now();
      const Image pt = path_traced(scene, rays, res, 256, 5);
      report("pt", "256 passes", pt, since(t));
    }
    struct Run {
      const char* method;
      Method m;
      int cols;
      bool crease;
    };
    const Run runs[] = {{"vpl", Method::Vpl, 0, false},
                        {"vsl", Method::Vsl, 0, false},
                        {"vsl-crease", Method::Vsl, 0, true},
                        {"vsl-mrcs", Method::Vsl, 300, true}};  // the defaults
    for (const Run& r : runs) {
      RenderSettings s;
      s.width = s.height = res;
      s.quiet = true;
      s.method = r.m;
      s.lights = lights;
      s.cols = r.cols;
      s.vsl_crease = r.crease;
      const auto t = Clock::now();
      const Image img = render(ctx, scene, s).image;
      report(r.method, r.cols ? cat("MRCS 300 rows, ", r.cols, " columns") : std::string("brute force"), img, since(t));
    }
    const std::string csv_path = cat(out_dir, "/consistency-", stem, ".csv");
    write_text_file(csv_path, csv);  // atomically
    std::printf("wrote %s\n", csv_path.c_str());
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "vsl-consistency: error: %s\n", e.what());
    return 1;
  }
}
