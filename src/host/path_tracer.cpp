#include "host/path_tracer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.h"
#include "core/random.h"
#include "core/sampling.h"
#include "host/light_sources.h"
#include "scene/surface_material.h"
#include "scene/camera.h"
#include "shared/brdf.h"

namespace vsl {

namespace {

using Clock = std::chrono::steady_clock;
constexpr float kPi = 3.14159265358979f;

// What next-event estimation needs about the sources.
struct Lights {
  SourceTable table;
  std::unordered_map<std::uint32_t, std::size_t> source_of_triangle;  // emissive triangle -> source
  float magnitude = 1.0f;
  float environment_probability = 0.0f;  // of NEE picking the environment
};

float power_heuristic(float a, float b) {
  const float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

// A uniform point on triangle tri; b1, b2 its barycentrics (Embree's u, v).
glm::vec3 triangle_point(const Scene& s, std::uint32_t tri, float u1, float u2, glm::vec3& ng, float& area,
                         float& b1, float& b2) {
  const glm::vec3 a = s.vertices[s.indices[3 * tri]].position;
  const glm::vec3 b = s.vertices[s.indices[3 * tri + 1]].position;
  const glm::vec3 c = s.vertices[s.indices[3 * tri + 2]].position;
  const glm::vec3 n = glm::cross(b - a, c - a);
  area = 0.5f * glm::length(n);
  ng = area > 0.0f ? n / (2.0f * area) : glm::vec3(0, 0, 1);
  const float su = std::sqrt(u1);
  b1 = su * (1.0f - u2);
  b2 = su * u2;
  return (1.0f - su) * a + b1 * b + b2 * c;
}

// Emitted radiance of a surface hit toward -dir, respecting sidedness.
glm::vec3 emitted(const Scene& s, const SurfacePoint& sp) {
  if (sp.material < 0) return glm::vec3(0.0f);
  const Material& m = s.materials[std::size_t(sp.material)];
  if (!m.emissive() || (!sp.front && !m.double_sided)) return glm::vec3(0.0f);
  return emission_at(s, m, attributes_of(sp, sp.ns));
}

// The solid-angle density with which NEE picks the emitter point `sp` seen
// from a point at distance t along unit dir.
float light_pdf(const Scene& s, const Lights& L, const Hit& hit, const SurfacePoint& sp, const glm::vec3& dir) {
  const auto it = L.source_of_triangle.find(hit.triangle);
  if (it == L.source_of_triangle.end()) return 0.0f;
  const LightSource& src = L.table.sources[it->second];
  const EmissiveTriangle& et = L.table.triangles[std::size_t(src.index)];
  const float cos_l = std::abs(glm::dot(sp.ng, dir));
  if (!(cos_l > 0.0f) || !(et.area > 0.0f)) return 0.0f;
  (void)s;
  return float(src.probability) / et.area * hit.t * hit.t / cos_l;
}

// One NEE sample at x: radiance times BRDF times cos over pdf, MIS-weighted
// for area lights. `bp`, `fr`, `w_o` describe the surface.
glm::vec3 next_event(const Scene& s, const RayScene& rays, const Lights& L, const glm::vec3& x, const glm::vec3& ng,
                     const shader::BrdfParams& bp, const shader::Frame& fr, const glm::vec3& w_o, Pcg32& rng,
                     std::uint64_t& rays_cast) {
  if (!L.table.any()) return glm::vec3(0.0f);
  const float u = rng.uniform();
  const std::size_t k = std::min<std::size_t>(
      std::size_t(std::upper_bound(L.table.cdf.begin(), L.table.cdf.end(), double(u)) - L.table.cdf.begin()) - 1,
      L.table.sources.size() - 1);
  const LightSource& src = L.table.sources[k];
  if (!(src.probability > 0.0)) return glm::vec3(0.0f);
  const float p_src = float(src.probability);
  glm::vec3 wi, radiance;
  glm::vec3 target(0.0f);  // where the shadow ray ends; none for a directional light
  bool finite_target = true;
  float pdf_light = 0.0f;
  bool delta = true;
  switch (src.type) {
    case LightSource::Type::Triangle: {
      const EmissiveTriangle& et = L.table.triangles[std::size_t(src.index)];
      glm::vec3 nl;
      float area, b1, b2;
      const glm::vec3 p = triangle_point(s, et.triangle, rng.uniform(), rng.uniform(), nl, area, b1, b2);
      glm::vec3 d = p - x;
      const float d2 = glm::dot(d, d);
      if (!(d2 > 0.0f) || !(area > 0.0f)) return glm::vec3(0.0f);
      wi = d / std::sqrt(d2);
      const Material& m = s.materials[std::size_t(et.material)];
      float cos_l = -glm::dot(nl, wi);
      if (m.double_sided) cos_l = std::abs(cos_l);
      if (cos_l <= 0.0f) return glm::vec3(0.0f);
      pdf_light = p_src / area * d2 / cos_l;
      radiance = emission_at(s, m, triangle_attributes(s, et.triangle, b1, b2)) / pdf_light;
      delta = false;
      // The shadow ray ends just off the emitter, on x's side of it.
      target = offset_ray_origin(p, glm::dot(nl, x - p) >= 0.0f ? nl : -nl, L.magnitude);
      break;
    }
    case LightSource::Type::Point:
    case LightSource::Type::Spot: {
      const PunctualLight& pl = s.lights[std::size_t(src.index)];
      glm::vec3 d = pl.position - x;
      const float d2 = glm::dot(d, d);
      if (!(d2 > 0.0f)) return glm::vec3(0.0f);
      wi = d / std::sqrt(d2);
      target = pl.position;
      float att = 1.0f;
      if (src.type == LightSource::Type::Spot) {
        const float ci = std::cos(pl.inner_cone), co = std::cos(pl.outer_cone);
        const float t = std::clamp((glm::dot(pl.direction, -wi) - co) / std::max(ci - co, 1e-6f), 0.0f, 1.0f);
        att = t * t;
      }
      radiance = pl.color * pl.intensity * att / d2 / p_src;
      break;
    }
    case LightSource::Type::Directional: {
      const PunctualLight& pl = s.lights[std::size_t(src.index)];
      wi = -glm::normalize(pl.direction);
      radiance = pl.color * pl.intensity / p_src;
      finite_target = false;
      break;
    }
    case LightSource::Type::Environment: {
      float pdf = 0.0f;
      wi = s.environment.sample(glm::vec2(rng.uniform(), rng.uniform()), pdf);
      if (!(pdf > 0.0f)) return glm::vec3(0.0f);
      pdf_light = p_src * pdf;
      radiance = s.environment.radiance(wi) / pdf_light;
      delta = false;
      finite_target = false;
      break;
    }
  }
  const float cos_x = glm::dot(fr.n, wi);
  if (cos_x <= 0.0f || glm::dot(ng, wi) <= 0.0f) return glm::vec3(0.0f);
  const glm::vec3 f = shader::brdf_eval(bp, fr, w_o, wi);
  if (f.x <= 0.0f && f.y <= 0.0f && f.z <= 0.0f) return glm::vec3(0.0f);
  ++rays_cast;
  const glm::vec3 o = offset_ray_origin(x, ng, L.magnitude);
  if (finite_target ? rays.segment_occluded(o, target) : rays.occluded(o, wi, 1e30f)) return glm::vec3(0.0f);
  const float w = delta ? 1.0f : power_heuristic(pdf_light, shader::brdf_pdf(bp, fr, w_o, wi));
  return w * radiance * f * cos_x;
}

glm::vec3 trace_path(const Scene& s, const RayScene& rays, const Lights& L, glm::vec3 o, glm::vec3 d, int max_depth,
                     bool indirect_only, Pcg32& rng, std::uint64_t& rays_cast) {
  glm::vec3 radiance(0.0f), beta(1.0f);
  float prev_pdf = 0.0f;  // BRDF pdf of the direction that led here; 0 = camera
  for (int depth = 0; depth <= max_depth; ++depth) {
    Hit hit;
    ++rays_cast;
    if (!rays.intersect(o, d, 1e30f, hit)) {
      // Escaped: the environment's light, MIS-weighted against NEE after a
      // bounce, counted like emission found by the path.
      if (s.environment.present() && (!indirect_only || depth >= 2)) {
        const float w = depth == 0 ? 1.0f
                                   : power_heuristic(prev_pdf, L.environment_probability * s.environment.pdf(d));
        radiance += beta * s.environment.radiance(d) * w;
      }
      break;
    }
    const SurfacePoint sp = surface_at(s, hit, d);
    // Emission found by the path: whole at the camera, MIS-weighted against
    // NEE after a bounce. Indirect-only keeps what arrives at the first
    // surface after a reflection: emission from depth 2 on.
    const glm::vec3 le = emitted(s, sp);
    if (le.x > 0.0f || le.y > 0.0f || le.z > 0.0f) {
      const bool counted = indirect_only ? depth >= 2 : true;
      if (counted) {
        const float w = depth == 0 ? 1.0f : power_heuristic(prev_pdf, light_pdf(s, L, hit, sp, d));
        radiance += beta * le * w;
      }
    }
    if (depth == max_depth || sp.material < 0) break;
    const Material& m = s.materials[std::size_t(sp.material)];
    const SurfaceMaterial sm = evaluate_material(s, m, attributes_of(sp, sp.ns));
    const shader::BrdfParams bp = shader::make_brdf_params(sm.base_color, sm.metallic, sm.roughness,
                                                           m.anisotropy_strength, m.ior, m.specular, m.specular_color);
    const shader::Frame fr =
        shader::make_frame(sm.normal, glm::vec3(sp.tangent), sp.tangent.w < 0.0f ? -1.0f : 1.0f, m.anisotropy_rotation);
    const glm::vec3 w_o = -d;
    const glm::vec3 x = sp.p;
    if (!indirect_only || depth >= 1) radiance += beta * next_event(s, rays, L, x, sp.ng, bp, fr, w_o, rng, rays_cast);

    glm::vec3 wi;
    const glm::vec3 u(rng.uniform(), rng.uniform(), rng.uniform());
    if (!shader::brdf_sample(bp, fr, w_o, u, wi)) break;
    if (glm::dot(wi, sp.ng) <= 0.0f) break;  // below the geometric surface
    const float pdf = shader::brdf_pdf(bp, fr, w_o, wi);
    if (!(pdf > 0.0f)) break;
    beta *= shader::brdf_eval(bp, fr, w_o, wi) * glm::dot(fr.n, wi) / pdf;
    if (!(beta.x >= 0.0f && beta.y >= 0.0f && beta.z >= 0.0f) || !std::isfinite(beta.x + beta.y + beta.z)) break;
    prev_pdf = pdf;
    // Russian roulette from the fourth vertex on.
    if (depth >= 3) {
      const float q = std::min(0.95f, std::max({beta.x, beta.y, beta.z}));
      if (rng.uniform() >= q) break;
      beta /= q;
    }
    o = offset_ray_origin(x, sp.ng, sp.magnitude);
    d = wi;
  }
  return radiance;
}

}  // namespace

PathTraceResult path_trace(const Scene& scene, const RayScene& rays, const PathTracerOptions& opt) {
  const auto t0 = Clock::now();
  Lights L;
  L.table = build_sources(scene);
  for (std::size_t k = 0; k < L.table.sources.size(); ++k) {
    if (L.table.sources[k].type == LightSource::Type::Triangle)
      L.source_of_triangle[L.table.triangles[std::size_t(L.table.sources[k].index)].triangle] = k;
    if (L.table.sources[k].type == LightSource::Type::Environment)
      L.environment_probability = float(L.table.sources[k].probability);
  }
  L.magnitude = std::max({std::abs(scene.bounds.lo.x), std::abs(scene.bounds.lo.y), std::abs(scene.bounds.lo.z),
                          std::abs(scene.bounds.hi.x), std::abs(scene.bounds.hi.y), std::abs(scene.bounds.hi.z), 1e-6f});
  const Camera cam = active_camera(scene);
  const int W = opt.width, H = opt.height;
  const int X0 = opt.x0, Y0 = opt.y0, X1 = opt.x1 < 0 ? W : opt.x1, Y1 = opt.y1 < 0 ? H : opt.y1;
  if (X0 < 0 || Y0 < 0 || X1 > W || Y1 > H || X0 >= X1 || Y0 >= Y1)
    fail("path tracer: window ", X0, "..", X1, " x ", Y0, "..", Y1, " is empty or outside ", W, "x", H);
  const int TW = X1 - X0, TH = Y1 - Y0;
  std::vector<glm::dvec3> sum(std::size_t(TW) * TH, glm::dvec3(0.0));
  PathTraceResult out;
  out.threads = tbb::this_task_arena::max_concurrency();
  const int total = std::max(1, opt.spp);
  const int first = opt.pass_first, end = opt.pass_end > 0 ? opt.pass_end : total;
  if (first < 0 || first >= end || end > total)
    fail("path tracer: passes ", first, ":", end, " are not a range of 0:", total);
  // When the last pass began: time_limit_fits predicts the next from it.
  double t_last = std::chrono::duration<double>(Clock::now() - t0).count();
  for (int pass = first; pass < end; ++pass) {
    if (opt.stop && opt.stop->load()) break;
    const double t_pass = std::chrono::duration<double>(Clock::now() - t0).count();
    if (opt.time_limit > 0.0 && pass > first &&
        t_pass + (opt.time_limit_fits ? t_pass - t_last : 0.0) >= opt.time_limit)
      break;
    t_last = t_pass;
    // The raster path's jitter: the pixel centre for one sample, else R2.
    const glm::vec2 j = opt.pixel_positions > 0
                            ? pixel_jitter(uint32_t(pass % opt.pixel_positions), uint32_t(opt.pixel_positions), opt.seed)
                            : pixel_jitter(uint32_t(pass), uint32_t(total), opt.seed);
    std::atomic<std::uint64_t> pass_rays{0};
    tbb::parallel_for(Y0, Y1, [&](int y) {
      std::uint64_t row_rays = 0;  // one atomic add per row keeps the hot loop free of shared writes
      for (int x = X0; x < X1; ++x) {
        const std::uint64_t pixel = std::uint64_t(y) * W + x;  // the whole image's index: its stream
        // Nearby PCG streams are correlated: hash (seed, pass, pixel) instead.
        Pcg32 rng(splitmix64(opt.seed ^ splitmix64((std::uint64_t(pass) << 40) ^ pixel)), 0);
        glm::vec3 o, d;
        camera_ray(cam, W, H, float(x) + j.x, float(y) + j.y, o, d);
        const glm::vec3 c = trace_path(scene, rays, L, o, d, opt.max_depth, opt.indirect_only, rng, row_rays);
        if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z))
          sum[std::size_t(y - Y0) * TW + std::size_t(x - X0)] += glm::dvec3(c);
      }
      pass_rays.fetch_add(row_rays, std::memory_order_relaxed);
    });
    out.rays += pass_rays.load();
    out.passes = pass + 1 - first;
    out.paths += std::uint64_t(TW) * TH;
    if (opt.on_progress) opt.on_progress(out.passes, end - first);
    if (opt.checkpoint > 0 && out.passes % opt.checkpoint == 0 && opt.on_checkpoint) {
      Image img(TW, TH);
      for (std::size_t i = 0; i < sum.size(); ++i) {
        const glm::dvec3 v = sum[i] / double(out.passes);
        img.rgba[4 * i] = float(v.x), img.rgba[4 * i + 1] = float(v.y), img.rgba[4 * i + 2] = float(v.z);
        img.rgba[4 * i + 3] = 1.0f;
      }
      opt.on_checkpoint(img, out.passes);
    }
  }
  out.image = Image(TW, TH);
  const double n = std::max(1, out.passes);
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const glm::dvec3 v = sum[i] / n;
    out.image.rgba[4 * i] = float(v.x), out.image.rgba[4 * i + 1] = float(v.y), out.image.rgba[4 * i + 2] = float(v.z);
    out.image.rgba[4 * i + 3] = 1.0f;
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace vsl
