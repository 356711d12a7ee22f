// Everything a render needs besides the scene, and what it reports back.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "shared/method.h"

namespace vsl {


const char* method_name(Method m);

// Pixels [x0, x1) x [y0, y1) of an image.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

struct RenderSettings;
// The pixels a render writes: --crop's window of width x height (pbrt's
// --cropwindow: ceil(x0 W) up to ceil(x1 W), and so in y), else all.
PixelRect crop_rect(const RenderSettings& s);
bool cropped(const RenderSettings& s);
// --passes' end: pass_end, or spp when no range was given.
int pass_range_end(const RenderSettings& s);
// Every setting that changes the image but the crop and the pass range, as
// one line: parts of one image (tiles, pass ranges) must share it.
std::string settings_key(const RenderSettings& s);
// Where G-buffer sample k of a render lies in its pixels, in [0, 1)^2.
glm::vec2 gbuffer_jitter(const RenderSettings& s, int sample);

// Where the MRCS rows are evaluated (render/rows.h).
enum class RowsDevice { Host, Gpu };
// How the columns shade: a compute pass, or a full-screen fragment pass per
// batch blending into the image (docs/bench.md compares them).
enum class ColumnsPass { Compute, Raster };

struct RenderSettings {
  Method method = Method::Vsl;
  // Many-light methods (vsl, vpl, vpl-clamped).
  std::uint64_t lights = 10000;  // virtual lights to trace
  int rows = 300;                // MRCS rows (sampled pixels)
  int cols = 300;                // MRCS columns (representatives); 0 = all lights
  RowsDevice rows_device = RowsDevice::Host;  // docs/bench.md, "MRCS rows"
  // Raster measured 3-4% faster on lavapipe (docs/bench.md); where a device
  // cannot blend into RGBA32F the compute pass is used instead.
  ColumnsPass columns_pass = ColumnsPass::Raster;
  int radius_k = 10;
  float radius_scale = 2.0f;    // measured with MRCS: docs/radius.md
  float vsl_samples = 1.0f;      // multiplier of the VSL sample count
  // The authors' crease normalisation (shared/vsl.h, vsl_light_area). On:
  // tools/consistency.sh measured the crease pixels' energy closer to the
  // path tracer on all five shipped scenes, relMSE lower on four of them.
  bool vsl_crease = true;
  float clamp = 0.01f;           // vpl-clamped: largest RGB channel per light
  bool indirect_only = false;    // drop the bounce-0 (direct) lights
  // Longest light path in scattering events (pbrt's maxdepth), the same for
  // every method: the path tracer gathers at its first max_depth vertices,
  // the light tracer keeps records up to bounce max_depth - 1 (a bounce-b
  // record lights the receiver by a path of b + 1 scattering events).
  int max_depth = 32;
  int light_shadow_resolution = 256;  // shadow maps of virtual lights and rows
  std::uint64_t cluster_seed = 1;     // MRCS rows and representatives
  float mrcs_uniform_mix = 0.05f;     // defensive share of uniform picks per cluster
  // The progressive methods (pt, vsl-progressive): --spp passes unless
  // --time-limit seconds pass first; --checkpoint K writes every K passes.
  double time_limit = 0.0;
  int checkpoint = 0;
  // Stop before a pass that the last pass says would end past time_limit,
  // instead of after it (--budget). The second pass is predicted as the
  // first less first_pass_setup: what the first spends on what later passes
  // reuse (its shadow maps' first allocation and touch).
  bool time_limit_fits = false;
  double first_pass_setup = 0.0;
  // vsl-progressive: pass i's radii are r_i^2 = r_{i-1}^2 (i + alpha) / (i + 1)
  // (render/progressive.h); 1 keeps them. 2/3 as pbrt-v4's SPPM: 1/2 was
  // better on cornell-glossy, where the radius bias dominates, and worse on
  // the glossier tableau, where each pass's variance grew faster than the
  // mean averaged it (README, Methods).
  float radius_alpha = 2.0f / 3.0f;
  // A progressive pass's G-buffer samples: numbers jitter_pass * spp + k of
  // one fixed sequence (the same for every seed), so that the passes
  // stratify the pixel together and two progressive renders of as many
  // passes sample the same positions. -1: the render's own (pixel centres
  // at --spp 1).
  int jitter_pass = -1;
  // --pixel-centres: every sample of every method at the pixel centre (the
  // sweeps compare with centre-sampled references pixel for pixel).
  bool pixel_centres = false;
  int width = 512;
  int height = 512;
  // --crop X0,X1,Y0,Y1 in fractions of the image (crop_rect). Every
  // many-light render still traces, rows and clusters for the whole image,
  // so a tile's pixels are exactly the whole render's.
  double crop[4] = {0.0, 1.0, 0.0, 1.0};
  // --passes A:B (pt, vsl-progressive): passes A to B - 1 of the spp-pass
  // run, whose mean is the output; pass_end 0 = spp.
  int pass_first = 0, pass_end = 0;
  int spp = 1;                 // jittered G-buffer samples per pixel
  std::uint64_t seed = 1;
  int area_samples = 64;       // shadow-mapped point samples over all area emitters
  int env_samples = 256;       // shadow-mapped directions sampled from the environment (docs/env-samples.md)
  int shadow_resolution = 512; // texels per shadow-map side
  float normal_offset = 1.5f;  // shadow normal offset, in texels
  // Shadow geometry simplified to this error, a fraction of the scene's
  // extent (0 = off). 1e-4 is a few percent of a 256^2 cube-map texel a
  // scene radius away; docs/bench.md measures the trade.
  float shadow_simplify = 1e-4f;
  bool shadow_cull = true;     // draw only the clusters each shadow view can see (render/shadow_clusters.h)
  bool light_cull = true;      // columns: shade only the lights each screen tile may receive, cone-only ones by the lean loop (render/light_cull.h)
  // Bytes of shadow maps per batch. On lavapipe the first touch of fresh
  // device memory is slow (a VM faults in every page), and more, smaller
  // batches reuse one image: 64 MiB drew the default render's maps in half
  // the time of 256 (docs/bench.md).
  std::size_t shadow_memory = std::size_t(64) << 20;
  bool quiet = false;
  bool check = false;  // --check: count NaN/Inf after each stage (RenderStats::nonfinite)
};

struct RenderStats {
  std::vector<std::pair<std::string, double>> stage_seconds;  // GPU time per stage
  std::size_t lights = 0;       // shadow-mapped lights (punctual + area samples)
  std::size_t shadow_maps = 0;  // rendered views (cube faces and ortho maps)
  std::uint64_t shadow_triangles = 0;  // triangles drawn into them, summed over views (after culling)
  int batches = 0;
  std::vector<std::pair<std::string, double>> host_seconds;  // CPU stages
  std::size_t virtual_lights = 0;  // traced (after --indirect-only)
  std::size_t rows = 0;            // MRCS rows evaluated
  std::size_t columns = 0;         // lights shaded over the image
  // MRCS over the passes: lights that no row receives light from (summed;
  // one cluster, whose representative stands for them all), the largest
  // representative weight with its cluster's size, and the largest weight
  // over cluster size (at most 1 / the defensive mix: a light the rows
  // barely saw, picked by the mix; where it lights pixels no row sampled it
  // paints a blotch).
  std::uint64_t mrcs_empty_columns = 0;
  double mrcs_largest_weight = 0.0;
  std::size_t mrcs_largest_weight_cluster = 0;
  double mrcs_max_weight_over_size = 0.0;
  // Columns' light culling: (8x8 tile, light) pairs shaded, of those whose
  // tile has receivers, summed over batches and --spp samples; of those
  // shaded, the pairs the cone-only loop took.
  std::uint64_t tile_light_pairs_kept = 0, tile_light_pairs = 0, tile_light_pairs_cone_only = 0;
  // --check: NaN/Inf values found after each stage, in order (lights, rows,
  // gbuffer, then columns or shading).
  std::vector<std::pair<std::string, std::size_t>> nonfinite;
  struct PathTracer {  // method pt
    int passes = 0;
    std::uint64_t paths = 0, rays = 0;
    int threads = 0;
    double seconds = 0.0;
  } path_tracer;
  struct Progressive {  // method vsl-progressive (render/progressive.h)
    int passes = 0;
    double alpha = 1.0;
    double last_radius_factor = 1.0;  // the last pass's radius over the first's
    double relative_error = -1.0;     // RunningMean::relative_error (4 passes or more)
    double seconds = 0.0;
  } progressive;
  void add_time(const std::string& stage, double seconds);
  double time(const std::string& stage) const;       // a GPU stage's seconds (0: none)
  double host_time(const std::string& stage) const;  // a CPU stage's seconds (0: none)
  // Adds another render's times and counts (a progressive render's passes);
  // `lights` is per render, so it is taken, not summed.
  void accumulate(const RenderStats& pass);
};

}  // namespace vsl
