// The material model in every estimator (issue 13): the G-buffer's texture
// lookups against the CPU's (scene/surface_material.cpp), texel for texel.
// A plane with every texture role (sRGB base colour through a rotated,
// scaled KHR_texture_transform, linear metallic-roughness with clamped
// addressing, a mirrored normal map, an sRGB emissive texture on
// TEXCOORD_1) and vertex colours, lit by VPLs without occluders: the GPU's
// column shading and emission equal the CPU's gather at the pixel centres.
#include <cmath>

#include <gtest/gtest.h>

#include "core/random.h"
#include "host/light_tracer.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "render/renderer.h"
#include "scene/builder.h"
#include "scene/camera.h"
#include "support/agreement.h"
#include "support/cpu_many_light.h"
#include "support/estimators.h"
#include "support/gpu.h"

using namespace vsl;

namespace {

Texture pattern(int w, int h, std::uint64_t seed, Wrap ws, Wrap wt) {
  Texture t;
  t.width = w;
  t.height = h;
  t.wrap_s = ws;
  t.wrap_t = wt;
  Pcg32 rng(seed);
  for (int i = 0; i < w * h * 4; ++i) t.rgba8.push_back(std::uint8_t(40 + rng.uniform() * 215));
  return t;
}

TextureRef ref(int texture, int texcoord, float rotation, glm::vec2 scale, glm::vec2 offset) {
  TextureRef r;
  r.texture = texture;
  r.texcoord = texcoord;
  const float c = std::cos(rotation), s = std::sin(rotation);
  r.row_u = glm::vec3(c * scale.x, s * scale.y, offset.x);
  r.row_v = glm::vec3(-s * scale.x, c * scale.y, offset.y);
  return r;
}

Scene textured_plane() {
  Scene s;
  s.textures = {pattern(8, 8, 1, Wrap::Repeat, Wrap::Repeat), pattern(4, 4, 2, Wrap::Clamp, Wrap::Clamp),
                pattern(8, 4, 3, Wrap::Mirror, Wrap::Mirror), pattern(4, 8, 4, Wrap::Repeat, Wrap::Clamp)};
  Material m;
  m.base_color = glm::vec4(0.9f, 0.8f, 0.7f, 1.0f);
  m.metallic = 0.7f;
  m.roughness = 0.8f;
  m.emission = glm::vec3(0.3f, 0.2f, 0.1f);
  m.base_color_texture = ref(0, 0, 0.6f, {1.7f, 1.3f}, {0.2f, -0.1f});
  m.metallic_roughness_texture = ref(1, 0, 0.0f, {1.4f, 1.4f}, {-0.2f, -0.2f});
  m.normal_texture = ref(2, 0, -0.3f, {2.5f, 2.0f}, {0.0f, 0.0f});
  m.normal_scale = 0.8f;
  m.emissive_texture = ref(3, 1, 0.0f, {1.0f, 1.0f}, {0.0f, 0.0f});
  s.materials.push_back(m);
  add_grid(s, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 6, 6, 0);
  for (Vertex& v : s.vertices) {
    v.uv1 = glm::vec2(0.5f * v.position.y + 0.5f, 0.5f - 0.3f * v.position.x);
    v.color = glm::vec4(0.6f + 0.4f * v.position.x * v.position.x, 0.8f, 0.9f - 0.2f * v.position.y, 1.0f);
    v.tangent = glm::vec4(glm::normalize(glm::vec3(1.0f, 0.3f * v.position.y, 0.0f)), -1.0f);
  }
  s.bounds.extend(glm::vec3(0, 0, 1.2f));
  s.cameras.push_back(look_at_camera({0.2f, -1.4f, 1.9f}, {0.0f, 0.0f, 0.0f}, {0, 0, 1}, 0.9f));
  return s;
}

// Glossy surface lights above the plane, facing it.
std::vector<shader::VslLight> lights_above(int n) {
  std::vector<shader::VslLight> out;
  Pcg32 rng(17);
  for (int i = 0; i < n; ++i) {
    shader::VslLight L{};
    L.p_radius = glm::vec4(1.6f * rng.uniform() - 0.8f, 1.6f * rng.uniform() - 0.8f, 0.3f + rng.uniform(), 0.0f);
    L.n_kind = glm::vec4(glm::normalize(glm::vec3(0.2f * rng.uniform() - 0.1f, 0.2f * rng.uniform() - 0.1f, -1.0f)),
                         float(VL_SURFACE));
    L.w_in = glm::vec4(glm::normalize(glm::vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, -1.0f)), 0.3f);
    L.phi = glm::vec4(0.4f, 0.35f, 0.3f, 0.5f);
    L.base = glm::vec4(0.8f, 0.8f, 0.8f, 0.0f);
    L.tangent = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    L.specular = glm::vec4(1.0f);
    L.extra = glm::vec4(1.5f, 1.0f, 1.0f, 0.0f);
    out.push_back(L);
  }
  return out;
}

}  // namespace

TEST(MaterialTextures, GpuMatchesCpuTexelForTexel) {
  const Scene scene = textured_plane();
  const RayScene rays(scene);
  const auto lights = lights_above(40);
  auto ctx = test::make_test_context();
  RenderSettings s;
  s.width = 48;
  s.height = 40;
  s.quiet = true;
  s.method = Method::Vpl;
  s.cols = 0;
  const Image gpu = render_lights(*ctx, scene, s, lights).image;
  const Image cpu = test::cpu_many_light(scene, rays, lights, Method::Vpl, s.width, s.height, 1u);
  int compared = 0, close = 0;
  double sum_gpu = 0.0, sum_cpu = 0.0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const float* g = gpu.at(x, y);
      const float* c = cpu.at(x, y);
      const double m = std::max({c[0], c[1], c[2]});
      if (!(m > 1e-4)) continue;
      ++compared;
      const double err = std::max({std::abs(g[0] - c[0]), std::abs(g[1] - c[1]), std::abs(g[2] - c[2])}) / m;
      close += err < 0.01;
      sum_gpu += g[0] + g[1] + g[2];
      sum_cpu += c[0] + c[1] + c[2];
    }
  std::printf("textured plane: %d of %d pixels within 1%%; image means GPU/CPU %.5f\n", close, compared,
              sum_gpu / sum_cpu);
  EXPECT_GT(compared, 900);
  // Vulkan's bilinear weights have 8 sub-texel bits: a few pixels on texel
  // edges of the normal map differ by more.
  EXPECT_GE(close, compared - compared / 50);
  EXPECT_NEAR(sum_gpu / sum_cpu, 1.0, 2e-3);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

namespace {

// A Lambert plane z = 0 (albedo 0.6) under a point light, seen from above.
Scene lambert_plane(glm::vec3 light) {
  Scene s;
  Material m;
  m.base_color = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.specular = 0.0f;
  s.materials.push_back(m);
  add_grid(s, {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, 2, 2, 0);
  PunctualLight pl;
  pl.position = light;
  pl.intensity = 2.0f;
  s.lights.push_back(pl);
  s.cameras.push_back(look_at_camera({0.0f, -0.6f, 2.0f}, {0.0f, 0.0f, 0.0f}, {0, 0, 1}, 0.8f));
  return s;
}

// A constant texture encoding the unit tangent-space normal n.
Texture normal_map(glm::vec3 n) {
  Texture t;
  t.width = t.height = 1;
  const glm::vec3 e = glm::round((n * 0.5f + 0.5f) * 255.0f);
  t.rgba8 = {std::uint8_t(e.x), std::uint8_t(e.y), std::uint8_t(e.z), 255};
  return t;
}

}  // namespace

// A normal-mapped plane shades as the plane tilted to that normal: direct
// light a / pi I cos(n', l) / d^2 with n' the decoded map normal in the
// world (tangent +x, bitangent +y, normal +z), from the path tracer and the
// GPU's direct renderer alike.
TEST(MaterialTextures, NormalMappedPlaneIsTheTiltedPlane) {
  const glm::vec3 light(0.3f, 0.2f, 1.1f);
  Scene s = lambert_plane(light);
  s.textures.push_back(normal_map(glm::normalize(glm::vec3(0.35f, -0.2f, 1.0f))));
  s.materials[0].normal_texture.texture = 0;
  // What the renderers decode from the 8-bit texel.
  const Texture& t = s.textures[0];
  const glm::vec3 n = glm::normalize(glm::vec3(t.rgba8[0], t.rgba8[1], t.rgba8[2]) / 255.0f * 2.0f - 1.0f);
  const int W = 40, H = 32;
  const RayScene rays(s);
  PathTracerOptions po;
  po.width = W;
  po.height = H;
  po.spp = 1;
  po.pixel_positions = 1;
  const Image pt = path_trace(s, rays, po).image;
  auto ctx = test::make_test_context();
  RenderSettings rs;
  rs.width = W;
  rs.height = H;
  rs.quiet = true;
  rs.method = Method::Direct;
  const Image gpu = render(*ctx, s, rs).image;
  int checked = 0;
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      glm::vec3 o, d;
      camera_ray(s.cameras[0], W, H, px + 0.5f, py + 0.5f, o, d);
      const glm::vec3 x = o - d * (o.z / d.z);
      if (std::abs(x.x) > 0.95f || std::abs(x.y) > 0.95f) continue;
      const glm::vec3 to = light - x;
      const float cos_n = std::max(glm::dot(n, glm::normalize(to)), 0.0f);
      const float expect = 0.6f / 3.14159265f * 2.0f * cos_n / glm::dot(to, to);
      EXPECT_NEAR(pt.at(px, py)[0], expect, 1e-4f + 1e-3f * expect) << px << "," << py;
      EXPECT_NEAR(gpu.at(px, py)[0], expect, 2e-3f + 1e-2f * expect) << px << "," << py;
      ++checked;
    }
  EXPECT_GT(checked, 600);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// KHR_texture_transform equals UVs transformed beforehand: the same image
// from the GPU and from the path tracer.
TEST(MaterialTextures, TransformEqualsPretransformedUvs) {
  Scene a = textured_plane(), b = a;
  const TextureRef r = a.materials[0].base_color_texture;
  for (Vertex& v : b.vertices) v.uv = r.map(v.uv);
  b.materials[0].base_color_texture.row_u = glm::vec3(1, 0, 0);
  b.materials[0].base_color_texture.row_v = glm::vec3(0, 1, 0);
  // Only the base colour reads TEXCOORD_0 through a transform here.
  for (Scene* s : {&a, &b}) {
    s->materials[0].metallic_roughness_texture = TextureRef{};
    s->materials[0].normal_texture = TextureRef{};
  }
  const auto lights = lights_above(16);
  auto ctx = test::make_test_context();
  RenderSettings s;
  s.width = 40;
  s.height = 32;
  s.quiet = true;
  s.method = Method::Vpl;
  s.cols = 0;
  const Image ga = render_lights(*ctx, a, s, lights).image, gb = render_lights(*ctx, b, s, lights).image;
  const RayScene ra(a), rb(b);
  const Image ca = test::cpu_many_light(a, ra, lights, Method::Vpl, s.width, s.height, 1u);
  const Image cb = test::cpu_many_light(b, rb, lights, Method::Vpl, s.width, s.height, 1u);
  double worst_gpu = 0.0, worst_cpu = 0.0;
  for (std::size_t i = 0; i < ga.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double scale = std::max(double(ca.rgba[i]), 1e-3);
    worst_gpu = std::max(worst_gpu, std::abs(double(ga.rgba[i]) - gb.rgba[i]) / scale);
    worst_cpu = std::max(worst_cpu, std::abs(double(ca.rgba[i]) - cb.rgba[i]) / scale);
  }
  std::printf("texture transform vs pre-transformed UVs: worst relative difference GPU %.2e, CPU %.2e\n", worst_gpu,
              worst_cpu);
  EXPECT_LT(worst_gpu, 1e-4);  // affine: interpolation and transform commute, but for rounding
  EXPECT_LT(worst_cpu, 1e-4);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

namespace {

// A floor z = 0 under a 2 x 2 m roof at z = 0.5 and a point light above it;
// the camera looks down through the roof. With `mask`, the roof is whole
// with a 2 x 1 alpha texture (opaque left texel, clear right one: bilinear
// alpha crosses 0.5 at u = 0.5) and alphaMode MASK; otherwise only its left
// half exists. Both must render alike.
Scene masked_roof(bool mask) {
  Scene s;
  Material floor;
  floor.base_color = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
  floor.metallic = 0.0f;
  floor.specular = 0.0f;
  Material roof = floor;
  roof.base_color = glm::vec4(0.3f, 0.5f, 0.2f, 1.0f);
  if (mask) {
    Texture t;
    t.width = 2;
    t.height = 1;
    t.wrap_s = t.wrap_t = Wrap::Clamp;
    t.rgba8 = {255, 255, 255, 255, 255, 255, 255, 0};
    s.textures.push_back(t);
    roof.base_color_texture.texture = 0;
    roof.alpha_mode = AlphaMode::Mask;
    roof.alpha_cutoff = 0.5f;
  }
  s.materials = {floor, roof};
  add_grid(s, {-1.5f, -1.5f, 0}, {3, 0, 0}, {0, 3, 0}, 1, 1, 0);
  if (mask) {
    add_grid(s, {-1, -1, 0.5f}, {2, 0, 0}, {0, 2, 0}, 1, 1, 1);  // uv.x runs 0..1 along x
  } else {
    add_grid(s, {-1, -1, 0.5f}, {1, 0, 0}, {0, 2, 0}, 1, 1, 1);
  }
  PunctualLight pl;
  pl.position = glm::vec3(0.2f, 0.1f, 1.5f);
  pl.intensity = 2.0f;
  s.lights.push_back(pl);
  s.cameras.push_back(look_at_camera({0.0f, -0.3f, 2.6f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 1.0f));
  return s;
}

double mean_abs_diff(const Image& a, const Image& b, double& mean_b) {
  double d = 0.0, m = 0.0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) {
      d += std::abs(double(a.rgba[i]) - b.rgba[i]);
      m += b.rgba[i];
    }
  mean_b = m;
  return d;
}

}  // namespace

// A MASK cut-out equals the geometry with the hole cut: in the G-buffer, in
// the shadow maps and in the rays (the path tracer's camera rays, shadow
// rays and bounces all pass the hole).
TEST(MaterialTextures, MaskCutOutIsTheHole) {
  const Scene cut = masked_roof(true), hole = masked_roof(false);
  RenderSettings s;
  s.width = s.height = 48;
  s.quiet = true;
  auto ctx = test::make_test_context();
  double ref = 0.0;
  s.method = Method::Direct;
  const double direct = mean_abs_diff(render(*ctx, cut, s).image, render(*ctx, hole, s).image, ref);
  std::printf("MASK cut-out vs cut geometry: direct, mean |difference| / mean %.4f\n", direct / ref);
  EXPECT_LT(direct / ref, 0.01);  // the bilinear edge of the alpha against the straight cut: a pixel column
  // Culled shadow views draw the cut-outs through their own pipeline too.
  RenderSettings unculled = s;
  unculled.shadow_cull = false;
  const double culling = mean_abs_diff(render(*ctx, cut, s).image, render(*ctx, cut, unculled).image, ref);
  EXPECT_EQ(culling, 0.0);
  const RayScene rc(cut), rh(hole);
  PathTracerOptions po;
  po.width = po.height = 48;
  po.spp = 64;
  po.max_depth = 3;
  const Image pc = path_trace(cut, rc, po).image, ph = path_trace(hole, rh, po).image;
  const double pt = mean_abs_diff(pc, ph, ref);
  std::printf("MASK cut-out vs cut geometry: path tracer, mean |difference| / mean %.4f\n", pt / ref);
  EXPECT_LT(pt / ref, 0.03);  // both noisy (64 passes): the same seeds, the same paths but at the edge
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// A half-black emissive texture emits half the power: the triangles' powers
// (the texture integrated over each) sum to half the untextured ones, the
// light tracer's bounce-0 records carry half, and the path tracer and the
// direct renderer, which both sample the emitter by that power and weigh
// each point by its own texel, light the floor alike.
TEST(MaterialTextures, HalfBlackEmissiveTextureEmitsHalf) {
  Scene s;
  Material floor;
  floor.base_color = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
  floor.metallic = 0.0f;
  floor.specular = 0.0f;
  Material lamp = floor;
  lamp.base_color = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  lamp.emission = glm::vec3(5.0f);
  s.materials = {floor, lamp};
  add_grid(s, {-1.5f, -1.5f, 0}, {3, 0, 0}, {0, 3, 0}, 1, 1, 0);
  add_grid(s, {-0.4f, 0.4f, 1.0f}, {0.8f, 0, 0}, {0, -0.8f, 0}, 2, 2, 1);  // facing down, uv.x along x
  s.cameras.push_back(look_at_camera({0.0f, -2.2f, 1.6f}, {0.0f, 0.0f, 0.0f}, {0, 0, 1}, 0.9f));
  glm::dvec3 plain(0.0);
  for (const EmissiveTriangle& t : emissive_triangles(s)) plain += glm::dvec3(t.power);
  Texture t;
  t.width = 2;
  t.height = 1;
  t.wrap_s = t.wrap_t = Wrap::Clamp;
  t.rgba8 = {255, 255, 255, 255, 0, 0, 0, 255};
  s.textures.push_back(t);
  s.materials[1].emissive_texture.texture = 0;
  glm::dvec3 half(0.0);
  for (const EmissiveTriangle& e : emissive_triangles(s)) half += glm::dvec3(e.power);
  std::printf("half-black emitter: power %.4f of the untextured\n", half.x / plain.x);
  EXPECT_NEAR(half.x / plain.x, 0.5, 0.005);

  const RayScene rays(s);
  LightTraceOptions lo;
  lo.target_lights = 20000;
  lo.max_depth = 0;
  const LightSet set = trace_lights(rays, s, lo);
  glm::dvec3 records(0.0);
  for (const VirtualLight& l : set.lights) records += glm::dvec3(l.phi);
  std::printf("half-black emitter: bounce-0 records carry %.4f of the untextured power\n", records.x / plain.x);
  EXPECT_NEAR(records.x / plain.x, 0.5, 0.02);

  RenderSettings rs;
  rs.width = rs.height = 24;
  rs.quiet = true;
  rs.max_depth = 1;
  const std::vector<test::Region> image = {test::whole_image()};
  const test::Estimate pt = test::region_estimates(test::pt_runs(s, rs, 3, 32), image)[0];
  auto ctx = test::make_test_context();
  rs.method = Method::Direct;
  rs.area_samples = 256;
  const test::Estimate direct = test::region_estimates(test::gpu_runs(*ctx, s, rs, 4), image)[0];
  std::printf("half-black emitter: floor lit by the path tracer %s, by the direct renderer %s\n",
              test::describe(pt).c_str(), test::describe(direct).c_str());
  EXPECT_TRUE(test::agree(pt, direct, 4.0, 0.01, 0.0));
  EXPECT_EQ(ctx->validation_messages(), 0);
}
