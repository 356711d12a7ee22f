#include "host/light_tracer.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/error.h"
#include "core/random.h"
#include "host/light_sources.h"
#include "scene/surface_material.h"
#include "shared/brdf.h"

namespace vsl {

namespace {

bool finite3(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Russian-roulette survival: the largest ratio of the throughput to the
// path's starting power over the channels that started non-zero, at most 1.
// A path that keeps its power always survives; one that lost most of it is
// ended often but, when kept, is restored to about its starting power.
float survival(const glm::vec3& beta, const glm::vec3& phi0) {
  float q = 0.0f;
  for (int c = 0; c < 3; ++c)
    if (phi0[c] > 0.0f) q = std::max(q, beta[c] / phi0[c]);
  return std::min(q, 1.0f);
}

struct Tracer {
  const RayScene& rays;
  const Scene& scene;
  const SourceTable& table;
  std::uint64_t seed;
  int max_depth;

  // Appends path `index`'s records (at least the bounce-0 one) to `out`.
  void trace(std::uint64_t index, std::vector<VirtualLight>& out) const {
    Pcg32 rng(seed, index);
    const Emission e = sample_emission(scene, table, rng);
    out.push_back(e.record);
    const glm::vec3 phi0 = e.record.phi;
    glm::vec3 beta = phi0;
    glm::vec3 origin = e.origin;
    glm::vec3 dir = e.dir;
    for (int bounce = 1; bounce <= max_depth; ++bounce) {
      Hit hit;
      if (!rays.intersect(origin, dir, INFINITY, hit)) return;
      const SurfacePoint sp = surface_at(scene, hit, dir);
      if (sp.material < 0 || std::size_t(sp.material) >= scene.materials.size()) return;
      const Material& m = scene.materials[std::size_t(sp.material)];
      const glm::vec3 w_in = -dir;
      // Both faces reflect (see light_tracer.h): sp's normals already face
      // w_in's side. The shading normal is used unless w_in lies below its
      // horizon (bumpy interpolated normals); then the geometric one is, so
      // that every record has dot(n, w_in) > 0 and a BRDF that sees w_in.
      // (Cut-out holes never get here: RayScene's filter lets rays through them.)
      const SurfaceMaterial sm = evaluate_material(scene, m, attributes_of(sp, sp.ns));
      glm::vec3 n = sm.normal;
      if (!(glm::dot(n, w_in) > 0.0f)) n = sp.ng;
      if (!(glm::dot(n, w_in) > 0.0f)) return;  // exactly grazing
      const glm::vec3 base = sm.base_color;
      glm::vec4 tangent = sp.tangent;
      const float tl = glm::length(glm::vec3(tangent));
      tangent = tl > 1e-20f && std::isfinite(tl)
                    ? glm::vec4(glm::vec3(tangent) / tl, tangent.w)
                    : glm::vec4(1.0f, 0.0f, 0.0f, tangent.w);

      if (is_black(m, sm.metallic, base)) return;
      if (!is_perfect_mirror(sm.metallic, sm.roughness)) {
        VirtualLight r;
        r.kind = LightKind::Surface;
        r.p = sp.p;
        r.n = n;
        r.w_in = w_in;
        r.phi = beta;
        r.material = sp.material;
        r.bounce = bounce;
        r.base_color = base;
        r.metallic = sm.metallic;
        r.roughness = sm.roughness;
        r.tangent = tangent;
        out.push_back(r);
      }
      if (bounce == max_depth) return;

      // The renderer's BRDF construction, so light and shading agree.
      const shader::BrdfParams bp =
          shader::make_brdf_params(base, sm.metallic, sm.roughness, m.anisotropy_strength, m.ior,
                                   m.specular, m.specular_color);
      const shader::Frame fr =
          shader::make_frame(n, glm::vec3(tangent), tangent.w, m.anisotropy_rotation);
      const glm::vec3 u(rng.uniform(), rng.uniform(), rng.uniform());
      glm::vec3 w_out;
      if (!shader::brdf_sample(bp, fr, w_in, u, w_out)) return;
      // A shading-normal direction through the geometric surface would leak.
      if (!(glm::dot(w_out, sp.ng) > 0.0f)) return;
      const float pdf = shader::brdf_pdf(bp, fr, w_in, w_out);
      if (!(pdf > 0.0f) || !std::isfinite(pdf)) return;
      const glm::vec3 f = shader::brdf_eval(bp, fr, w_in, w_out);
      beta *= f * (glm::dot(n, w_out) / pdf);
      if (!finite3(beta)) return;
      if (bounce >= 2) {
        const float q = survival(beta, phi0);
        if (!(rng.uniform() < q)) return;
        beta /= q;
      }
      if (!(std::max(beta.x, std::max(beta.y, beta.z)) > 0.0f)) return;
      origin = offset_ray_origin(sp.p, sp.ng, sp.magnitude);
      dir = w_out;
    }
  }
};

// Paths [first, first + count) in fixed chunks, traced in parallel; the
// records come back in path order with each path's record count.
struct Batch {
  std::vector<std::vector<VirtualLight>> lights;    // per chunk
  std::vector<std::vector<std::uint32_t>> counts;  // per chunk, per path: its records
  std::vector<std::vector<std::uint32_t>> counted;  // per chunk, per path: those counted toward the target
};

constexpr std::uint64_t kChunk = 512;

Batch trace_batch(const Tracer& tracer, std::uint64_t first, std::uint64_t count, bool merge_directional) {
  const std::size_t chunks = std::size_t((count + kChunk - 1) / kChunk);
  Batch b;
  b.lights.resize(chunks);
  b.counts.resize(chunks);
  b.counted.resize(chunks);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t c = range.begin(); c != range.end(); ++c) {
                        const std::uint64_t lo = first + c * kChunk;
                        const std::uint64_t hi = std::min(first + count, lo + kChunk);
                        std::vector<VirtualLight>& out = b.lights[c];
                        std::vector<std::uint32_t>& n = b.counts[c];
                        std::vector<std::uint32_t>& k = b.counted[c];
                        out.reserve(std::size_t(hi - lo) * 4);
                        n.reserve(std::size_t(hi - lo));
                        k.reserve(std::size_t(hi - lo));
                        for (std::uint64_t i = lo; i < hi; ++i) {
                          const std::size_t before = out.size();
                          tracer.trace(i, out);
                          n.push_back(std::uint32_t(out.size() - before));
                          std::uint32_t counted = n.back();
                          if (merge_directional)
                            for (std::size_t r = before; r < out.size(); ++r)
                              counted -= out[r].kind == LightKind::Directional ||
                                                 out[r].kind == LightKind::EnvironmentSample
                                             ? 1u
                                             : 0u;
                          k.push_back(counted);
                        }
                      }
                    });
  return b;
}

}  // namespace

LightSet trace_lights(const RayScene& rays, const Scene& scene, const LightTraceOptions& options) {
  if (options.max_depth < 0) fail("light tracer: max_depth ", options.max_depth, " is negative");
  if (options.threads < 0) fail("light tracer: threads ", options.threads, " is negative");
  const SourceTable table = build_sources(scene);
  LightSet set;
  set.emitted_power = table.total_power;
  if (!table.any() || options.target_lights == 0) return set;

  const Tracer tracer{rays, scene, table, options.seed, options.max_depth};
  const std::uint64_t target = options.target_lights;
  tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
  set.lights.reserve(std::size_t(std::min<std::uint64_t>(target + 64, 1u << 26)));

  // Rounds: trace a batch sized from the counted lights per path seen so
  // far, take its paths in order until the target is met, drop the rest. The
  // result depends only on which paths are taken, never on the batch sizes.
  // A scene whose paths leave few counted records (a sun that mostly misses
  // the geometry) stops after max_paths paths.
  const std::uint64_t max_paths = 64 * target + 4096;
  std::uint64_t next = 0, counted = 0;
  std::size_t suns = 0;  // merged directional records, kept at the front
  bool done = false;
  while (!done) {
    const std::uint64_t remaining = target - counted;
    std::uint64_t batch;
    if (next == 0) {
      batch = std::min<std::uint64_t>(remaining, 4096);
    } else {
      const double per_path = std::max(double(counted) / double(next), 1.0 / 64.0);
      batch = std::uint64_t(std::ceil(double(remaining) / per_path * 1.02)) + 64;
    }
    batch = std::min(batch, max_paths - next);
    Batch b;
    arena.execute([&] { b = trace_batch(tracer, next, batch, options.merge_directional); });
    for (std::size_t c = 0; c < b.lights.size() && !done; ++c) {
      std::size_t at = 0;
      for (std::size_t i = 0; i < b.counts[c].size(); ++i) {
        const std::uint32_t n = b.counts[c][i];
        for (std::size_t r = at; r < at + n; ++r) {
          const VirtualLight& l = b.lights[c][r];
          if (options.merge_directional && l.kind == LightKind::EnvironmentSample) continue;
          if (options.merge_directional && l.kind == LightKind::Directional) {
            // Summed in path order: the same bits for every thread count.
            auto it = std::find_if(set.lights.begin(), set.lights.begin() + std::ptrdiff_t(suns),
                                   [&](const VirtualLight& d) { return d.n == l.n; });
            if (it != set.lights.begin() + std::ptrdiff_t(suns)) {
              it->phi += l.phi;
            } else {
              set.lights.insert(set.lights.begin() + std::ptrdiff_t(suns), l);
              ++suns;
            }
          } else {
            set.lights.push_back(l);
          }
        }
        at += n;
        counted += b.counted[c][i];
        ++next;
        if (counted >= target) {
          done = true;
          break;
        }
      }
    }
    done = done || next >= max_paths;
  }

  // The records carry power / P_s so far: divide by the path count.
  set.paths = next;
  const float inv = float(1.0 / double(set.paths));
  for (VirtualLight& l : set.lights) l.phi *= inv;
  return set;
}

}  // namespace vsl
