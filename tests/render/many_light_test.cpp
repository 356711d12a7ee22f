// The many-light renderer (render/many_light.cpp): GPU column shading
// against the CPU running the same shared code, MRCS against brute force,
// the VSL's VPL limit, clamping, and the seed's point in numbers.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "host/gather.h"
#include "host/pack_light.h"
#include "scene/camera.h"
#include "render/many_light.h"
#include "scene/builtin.h"
#include "shared/contribution.h"
#include "shared/vsl_cases.h"
#include "support/gpu.h"
#include "support/plane_pixels.h"
#include "support/image_stats.h"
#include "support/adversarial_scenes.h"
#include "support/scene_builder.h"

using namespace vsl;

namespace {

using vsl::test::mean_luminance;

// A glossy plane z = 0, seen from above at an angle.
Scene plane_scene() {
  Scene s;
  Material m;
  m.base_color = glm::vec4(0.7f, 0.6f, 0.5f, 1.0f);
  m.metallic = 0.5f;
  m.roughness = 0.4f;
  m.double_sided = true;
  s.materials.push_back(m);
  test::add_quad(s, {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, glm::vec3(0, 0, 1), 0);
  s.bounds.extend(glm::vec3(0, 0, 1.2f));
  Camera cam = test::look_at({0.0f, -1.5f, 1.8f}, glm::vec3(0.0f), {0, 0, 1}, 0.9f);
  cam.from_file = true;
  s.cameras.push_back(cam);
  return s;
}

// Surface lights hovering over the plane, facing it, glossy or diffuse.
std::vector<shader::VslLight> hovering_lights(int n, std::uint64_t seed) {
  std::vector<shader::VslLight> out;
  Pcg32 rng(seed);
  const test::Material* mats[] = {&test::kDiffuse, &test::kGlossy, &test::kAniso, &test::kPlastic};
  for (int i = 0; i < n; ++i) {
    const glm::vec3 p(1.6f * rng.uniform() - 0.8f, 1.6f * rng.uniform() - 0.8f, 0.15f + rng.uniform());
    shader::VslLight L = test::surface_light(*mats[i % 4], -p, glm::length(p), 0.05f + 0.2f * rng.uniform(),
                                             glm::vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, -1.0f));
    // surface_light puts the light at distance d along -p from the origin, facing the origin.
    L.p_radius = glm::vec4(p, L.p_radius.w);
    L.n_kind = glm::vec4(glm::normalize(glm::vec3(0.3f * (rng.uniform() - 0.5f), 0.3f * (rng.uniform() - 0.5f), -1.0f)),
                         float(VL_SURFACE));
    L.extra.z = 1.0f;  // bounce 1
    out.push_back(L);
  }
  return out;
}

RenderSettings small(int w, int h) {
  RenderSettings s;
  s.width = w;
  s.height = h;
  s.quiet = true;
  return s;
}


double mse(const Image& a, const Image& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) s += (double(a.rgba[i]) - b.rgba[i]) * (double(a.rgba[i]) - b.rgba[i]);
  return s / (3.0 * a.width * a.height);
}

// Column shading on the GPU equals the same shared code on the CPU, pixel by
// pixel, with the same sample sequence (no occluders: visibility is 1).
// Returns the render's batch count.
int expect_gpu_columns_match_cpu(Context& ctx, const std::vector<shader::VslLight>& lights, Method method,
                                 ColumnsPass pass) {
  const Scene scene = plane_scene();
  RenderSettings s = small(48, 40);
  s.method = method;
  s.cols = 0;
  s.clamp = 0.05f;
  s.columns_pass = pass;
  const RenderResult r = render_lights(ctx, scene, s, lights);
  const Camera& cam = scene.cameras[0];
  int compared = 0, close = 0;
  test::for_each_plane_pixel(cam, s.width, s.height, [&](int px, int py, glm::vec3 x, glm::vec3 d) {
      const shader::Receiver rec = make_receiver(scene, 0, x, glm::vec3(0, 0, 1), glm::vec4(1, 0, 0, 1), -d);
      glm::dvec3 cpu(0.0);
      const uint32_t pixel = uint32_t(py * s.width + px);
      for (uint32_t j = 0; j < lights.size(); ++j) {
        const shader::VslLight& L = lights[j];
        glm::vec3 c;
        if (method == Method::Vsl) {
          glm::vec3 axis;
          const float sin2 = shader::vsl_cone(rec, L, axis);
          c = shader::vsl_contribution(rec, shader::light_eval(L), shader::vsl_sample_count(rec, L, sin2, s.vsl_samples),
                                       shader::light_stream(pixel, j, uint32_t(s.seed)), s.vsl_crease);
        } else {
          c = shader::vpl_contribution(rec, L, method == Method::VplClamped,
                                       method == Method::VplClamped ? s.clamp : 0.0f);
        }
        cpu += glm::dvec3(c);
      }
      const float* g = r.image.at(px, py);
      const double scale = std::max({cpu.x, cpu.y, cpu.z, 1e-12});
      const double err = std::max({std::abs(g[0] - cpu.x), std::abs(g[1] - cpu.y), std::abs(g[2] - cpu.z)}) / scale;
      ++compared;
      if (err < 2e-3) ++close;
    }, 0.95f);
  EXPECT_GT(compared, 900);
  // A sample exactly on a cone's edge may be kept by one side and not the
  // other (their transcendentals differ in the last bit): a few pixels.
  EXPECT_GE(close, compared - compared / 200) << method_name(method) << ", " << lights.size() << " lights";
  return r.stats.batches;
}

}  // namespace

TEST(ManyLight, GpuColumnsMatchCpuEvaluation) {
  const auto lights = hovering_lights(64, 9);
  auto ctx = test::make_test_context();
  for (Method method : {Method::Vsl, Method::Vpl, Method::VplClamped})
    expect_gpu_columns_match_cpu(*ctx, lights, method, RenderSettings{}.columns_pass);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// More lights than one uniform-buffer window holds (512 on lavapipe): the
// batches split at the window, and each batch's window starts at its own
// first light, in both forms of the pass.
TEST(ManyLight, GpuColumnsPastOneLightWindow) {
  const auto lights = hovering_lights(1100, 21);
  auto ctx = test::make_test_context();
  for (ColumnsPass pass : {ColumnsPass::Compute, ColumnsPass::Raster})
    EXPECT_GE(expect_gpu_columns_match_cpu(*ctx, lights, Method::Vsl, pass), 3);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// MRCS is unbiased with respect to the brute-force render: the mean of K
// renders with independent clusterings approaches it with error ~ 1/K. The
// single-render error is averaged over all K renders, since one render's
// error is itself noisy (rare heavily weighted representatives).
TEST(ManyLight, MrcsConvergesToBruteForce) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s = small(32, 32);
  s.lights = 3000;
  s.rows = 64;
  s.cols = 48;
  s.light_shadow_resolution = 128;
  const auto lights = make_virtual_lights(scene, s);
  auto ctx = test::make_test_context();
  RenderSettings b = s;
  b.cols = 0;
  const Image brute = render_lights(*ctx, scene, b, lights).image;
  const int K = 16;
  Image sum(brute.width, brute.height);
  double single = 0.0;
  for (int k = 1; k <= K; ++k) {
    s.cluster_seed = std::uint64_t(k);
    const RenderResult r = render_lights(*ctx, scene, s, lights);
    EXPECT_EQ(r.stats.columns, 48u);
    single += mse(r.image, brute) / K;
    for (std::size_t i = 0; i < sum.rgba.size(); ++i) sum.rgba[i] += r.image.rgba[i] / float(K);
  }
  const double mean_error = mse(sum, brute);
  std::printf("MRCS vs brute force: single-render MSE %.3g, MSE of the mean of %d: %.3g (ratio %.1f)\n", single, K,
              mean_error, single / mean_error);
  ASSERT_GT(single, 0.0);
  // Expected ratio K = 16 for an unbiased estimator; a bias would cap it.
  EXPECT_GT(single / mean_error, 6.0);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// With a vanishing radius the VSL is the unclamped VPL (its far field
// everywhere), and clamping never adds light.
TEST(ManyLight, VanishingRadiusIsTheVplAndClampingOnlyRemoves) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s = small(40, 40);
  s.lights = 2000;
  s.cols = 0;
  s.light_shadow_resolution = 128;
  s.radius_scale = 1e-5f;
  auto ctx = test::make_test_context();
  const auto lights = make_virtual_lights(scene, s);
  s.method = Method::Vsl;
  const Image vsl = render_lights(*ctx, scene, s, lights).image;
  s.method = Method::Vpl;
  const Image vpl = render_lights(*ctx, scene, s, lights).image;
  s.method = Method::VplClamped;
  s.clamp = 0.002f;
  const Image clamped = render_lights(*ctx, scene, s, lights).image;
  double diff = 0.0, total = 0.0;
  int clamped_lower = 0;
  for (std::size_t i = 0; i < vpl.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    diff += std::abs(double(vsl.rgba[i]) - vpl.rgba[i]);
    total += vpl.rgba[i];
    EXPECT_LE(clamped.rgba[i], vpl.rgba[i] * (1.0f + 1e-5f) + 1e-7f) << "value " << i;
    if (clamped.rgba[i] < 0.99f * vpl.rgba[i]) ++clamped_lower;
  }
  ASSERT_GT(total, 0.0);
  EXPECT_LT(diff / total, 1e-3);
  EXPECT_GT(clamped_lower, 100);  // the clamp did bite
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// The seed's point (slides 16-19, the concert hall): where light reaches
// the eye by glossy-to-glossy transport, clamped VPLs with diffuse emission
// lose most of the indirect light that VSLs keep. A brushed-metal wall lit
// by a point light, reflected in a rough-metal floor; neither has a diffuse
// part.
TEST(ManyLight, ClampedVplLosesGlossyIndirectLight) {
  Scene scene;
  Material metal;
  metal.base_color = glm::vec4(0.9f, 0.85f, 0.8f, 1.0f);
  metal.metallic = 1.0f;
  metal.roughness = 0.3f;
  metal.double_sided = true;
  scene.materials.push_back(metal);
  auto quad = [&](glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec3 n) {
    test::add_quad(scene, {o, o + u, o + u + v, o + v}, n, 0);
  };
  quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1});      // floor
  quad({-1, 1, 0}, {2, 0, 0}, {0, 0, 1.5f}, {0, -1, 0});   // back wall, facing -y
  PunctualLight pl;
  pl.position = glm::vec3(0.0f, 0.4f, 1.0f);
  pl.intensity = 2.0f;
  scene.lights.push_back(pl);
  Camera cam;
  cam.position = glm::vec3(0.0f, -2.0f, 0.6f);
  cam.forward = glm::normalize(glm::vec3(0.0f, 1.0f, -0.25f));
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 0, 1)), cam.forward));
  cam.yfov = 0.9f;
  scene.cameras.push_back(cam);

  RenderSettings s = small(48, 48);
  s.lights = 4000;
  s.cols = 0;
  s.light_shadow_resolution = 128;
  s.indirect_only = true;
  auto ctx = test::make_test_context();
  const auto lights = make_virtual_lights(scene, s);
  s.method = Method::Vsl;
  const double vsl = mean_luminance(render_lights(*ctx, scene, s, lights).image);
  s.method = Method::VplClamped;
  const double clamped = mean_luminance(render_lights(*ctx, scene, s, lights).image);
  s.method = Method::Vpl;
  const double vpl = mean_luminance(render_lights(*ctx, scene, s, lights).image);
  ASSERT_GT(vsl, 0.0);
  std::printf("indirect mean luminance: vsl %.5g, vpl %.5g, vpl-clamped %.5g (clamped keeps %.1f%%)\n", vsl, vpl,
              clamped, 100.0 * clamped / vsl);
  // VSL keeps the energy of the unbiased VPL (a blur, not a loss) ...
  EXPECT_NEAR(vsl / vpl, 1.0, 0.15);
  // ... and clamped, diffuse-emission VPLs keep almost none of it.
  EXPECT_LT(clamped / vsl, 0.1);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Rows evaluated in many small batches (the shadow budget or the storage
// buffer range forces it for large light counts) give the same matrix, and
// so the same image, as rows evaluated together.
TEST(ManyLight, RowBatchingDoesNotChangeTheResult) {
  const Scene scene = load_scene("cornell");
  RenderSettings s = small(32, 32);
  s.lights = 1500;
  s.rows = 40;
  s.cols = 30;
  s.light_shadow_resolution = 64;
  s.rows_device = RowsDevice::Gpu;  // the rows' cube maps batched too
  auto ctx = test::make_test_context();
  const auto lights = make_virtual_lights(scene, s);
  const Image together = render_lights(*ctx, scene, s, lights).image;
  s.shadow_memory = 1;  // one cube (6 layers) per batch
  const RenderResult apart = render_lights(*ctx, scene, s, lights);
  EXPECT_EQ(apart.stats.rows, 40u);
  EXPECT_GE(apart.stats.batches, 30);
  double diff = 0.0, total = 0.0;
  for (std::size_t i = 0; i < together.rgba.size(); ++i) {
    diff += std::abs(double(together.rgba[i]) - apart.image.rgba[i]);
    total += std::abs(double(together.rgba[i]));
  }
  ASSERT_GT(total, 0.0);
  EXPECT_LT(diff / total, 1e-6);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Issue 12, finding 7: --spp passes draw independent VSL sample streams, so
// the quadrature noise falls as 1/spp in variance. Near spheres over a plane
// (cones up to the hemisphere) against a reference with 16x the samples per
// pass: 16 passes cut the MSE ~16x (they used to repeat one stream, and the
// pixel jitter alone barely decorrelated it).
TEST(ManyLight, SppAveragesIndependentQuadratures) {
  const Scene scene = plane_scene();
  const auto lights = hovering_lights(24, 4);
  auto ctx = test::make_test_context();
  RenderSettings s = small(32, 32);
  s.method = Method::Vsl;
  s.cols = 0;
  s.spp = 16;
  s.vsl_samples = 16.0f;
  const Image reference = render_lights(*ctx, scene, s, lights).image;
  s.vsl_samples = 1.0f;
  const Image sixteen = render_lights(*ctx, scene, s, lights).image;
  s.spp = 1;
  const Image one = render_lights(*ctx, scene, s, lights).image;
  const double e1 = mse(one, reference), e16 = mse(sixteen, reference);
  std::printf("VSL quadrature MSE: 1 pass %.3g, 16 passes %.3g (ratio %.1f)\n", e1, e16, e1 / e16);
  EXPECT_GT(e1 / e16, 8.0);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Issue 12, finding 6: the G-buffer keeps the vertex's bitangent sign, as
// the path tracer and the light records do. A plane with mirrored UVs
// (tangent w = -1) and a rotated anisotropic highlight: the GPU's column
// shading matches the CPU's with the mirrored frame, and not the unmirrored
// one (the sign turns the highlight the other way).
TEST(ManyLight, GpuKeepsTheBitangentSign) {
  Scene scene = plane_scene();
  scene.materials[0].metallic = 1.0f;
  scene.materials[0].roughness = 0.35f;
  scene.materials[0].anisotropy_strength = 0.9f;
  scene.materials[0].anisotropy_rotation = 0.7f;
  for (Vertex& v : scene.vertices) v.tangent = glm::vec4(1.0f, 0.0f, 0.0f, -1.0f);
  const auto lights = hovering_lights(48, 21);
  auto ctx = test::make_test_context();
  RenderSettings s = small(40, 32);
  s.method = Method::Vpl;
  s.cols = 0;
  const Image gpu = render_lights(*ctx, scene, s, lights).image;
  const Camera& cam = scene.cameras[0];
  double err_mirrored = 0.0, err_plain = 0.0, total = 0.0;
  test::for_each_plane_pixel(cam, s.width, s.height, [&](int px, int py, glm::vec3 x, glm::vec3 d) {
      for (float sign : {-1.0f, 1.0f}) {
        const shader::Receiver rec = make_receiver(scene, 0, x, glm::vec3(0, 0, 1), glm::vec4(1, 0, 0, sign), -d);
        glm::dvec3 cpu(0.0);
        for (const shader::VslLight& L : lights) cpu += glm::dvec3(shader::vpl_contribution(rec, L, false, 0.0f));
        const double diff = std::abs(gpu.at(px, py)[0] - cpu.x);
        (sign < 0.0f ? err_mirrored : err_plain) += diff;
        if (sign < 0.0f) total += cpu.x;
      }
    }, 0.95f);
  std::printf("bitangent sign: mean |GPU - CPU| / mean CPU: mirrored frame %.2e, unmirrored %.2e\n",
              err_mirrored / total, err_plain / total);
  EXPECT_LT(err_mirrored / total, 1e-3);
  EXPECT_GT(err_plain / total, 0.02) << "the sign must matter in this setup";
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Issue 12, finding 3: a sun in the MRCS rows. Its row entries used to be
// always shadowed (the lookup point lay past the row cube's far plane), so
// its column read zero, joined the empty-norm cluster and was shaded only
// when picked from it, with a huge weight. Now the rows see it: it is its
// own cluster, shaded in every render, and one clustering already matches
// brute force over the sunlit ground and the box's shadow.
TEST(ManyLight, SunInMrcsRows) {
  const Scene scene = test::sunlit_box_scene();
  RenderSettings s = small(32, 32);
  s.lights = 2000;
  s.rows = 64;
  s.cols = 32;
  s.light_shadow_resolution = 128;
  const auto lights = make_virtual_lights(scene, s);
  auto ctx = test::make_test_context();
  RenderSettings b = s;
  b.cols = 0;
  const Image brute = render_lights(*ctx, scene, b, lights).image;
  double worst = 0.0;
  for (int k = 1; k <= 4; ++k) {
    s.cluster_seed = std::uint64_t(k);
    const Image mrcs = render_lights(*ctx, scene, s, lights).image;
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < brute.rgba.size(); ++i)
      if (i % 4 != 3) {
        num += (double(mrcs.rgba[i]) - brute.rgba[i]) * (double(mrcs.rgba[i]) - brute.rgba[i]);
        den += double(brute.rgba[i]) * brute.rgba[i];
      }
    worst = std::max(worst, num / den);
  }
  std::printf("sun in MRCS rows: worst relative squared error of one clustering %.3g\n", worst);
  EXPECT_LT(worst, 0.01);
  EXPECT_EQ(ctx->validation_messages(), 0);
}
