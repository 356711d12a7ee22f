// The GPU direct-light render against analytic irradiance: a point light over
// a plane, with and without an occluder. Checks the G-buffer, the cube shadow
// maps, the falloff and the shading pass together; the BRDF itself is tested
// against analytic values in brdf_test.cpp.
#include <cmath>

#include <gtest/gtest.h>

#include "scene/camera.h"
#include "render/renderer.h"
#include "shared/brdf.h"
#include "support/gpu.h"
#include "support/plane_pixels.h"
#include "support/render_as.h"
#include "support/scene_builder.h"

using namespace vsl;

namespace {

// A square in a plane z = c.z, facing +z.
void add_quad(Scene& s, glm::vec3 c, float half, int material) {
  const glm::vec3 corners[4] = {c + glm::vec3(-half, -half, 0), c + glm::vec3(half, -half, 0),
                                c + glm::vec3(half, half, 0), c + glm::vec3(-half, half, 0)};
  test::add_quad(s, corners, glm::vec3(0, 0, 1), material);
}

struct PlaneScene {
  Scene scene;
  glm::vec3 light{0.1f, 0.05f, 1.0f};
  float intensity = 2.0f;
  float occluder_half = 0.2f;  // square at z = 0.5 when present
  bool occluder = false;
  PunctualLight::Type type = PunctualLight::Type::Point;
  glm::vec3 spot_dir = glm::normalize(glm::vec3(0.3f, 0.0f, -1.0f));
  float inner = 0.3f, outer = 0.5f;
  glm::vec3 sun_dir = glm::normalize(glm::vec3(0.2f, 0.4f, -1.0f));  // travel direction
  bool textured = false;
  glm::vec3 texel_left{0.0f}, texel_right{0.0f};  // linear values of the two texels
};

float srgb_to_linear(std::uint8_t v) {
  const float c = v / 255.0f;
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

// Relative change of the linear value for half an 8-bit step of sRGB code v.
float srgb_half_step_relative(std::uint8_t v) {
  const float c = v / 255.0f, h = 0.5f / 255.0f;
  const float lo = c - h <= 0.04045f ? (c - h) / 12.92f : std::pow((c - h + 0.055f) / 1.055f, 2.4f);
  const float hi = c + h <= 0.04045f ? (c + h) / 12.92f : std::pow((c + h + 0.055f) / 1.055f, 2.4f);
  return 0.5f * (hi - lo) / std::max(srgb_to_linear(v), 1e-6f);
}

constexpr std::uint8_t left_srgb[3] = {255, 128, 0};
constexpr std::uint8_t right_srgb[3] = {30, 64, 255};

PlaneScene make_plane_scene(bool occluder,
                            PunctualLight::Type type = PunctualLight::Type::Point,
                            bool textured = false) {
  PlaneScene ps;
  ps.occluder = occluder;
  ps.type = type;
  ps.textured = textured;
  Material m;
  m.base_color = glm::vec4(0.8f, 0.6f, 0.4f, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 0.5f;
  m.double_sided = true;
  ps.scene.materials.push_back(m);
  if (textured) {
    // Two colours, two texels each: with glTF's default repeat wrap and
    // linear filter, u in [1/8, 3/8] sees only the left one, [5/8, 7/8] the right.
    Texture t;
    t.width = 4;
    t.height = 1;
    const auto& L = left_srgb;
    const auto& R = right_srgb;
    t.rgba8 = {L[0], L[1], L[2], 255, L[0], L[1], L[2], 255, R[0], R[1], R[2], 255, R[0], R[1], R[2], 255};
    ps.texel_left = glm::vec3(srgb_to_linear(L[0]), srgb_to_linear(L[1]), srgb_to_linear(L[2]));
    ps.texel_right = glm::vec3(srgb_to_linear(R[0]), srgb_to_linear(R[1]), srgb_to_linear(R[2]));
    ps.scene.textures.push_back(t);
    ps.scene.materials[0].base_color_texture.texture = 0;
    ps.scene.materials[0].base_color = glm::vec4(1.0f);
  }
  add_quad(ps.scene, glm::vec3(0.0f), 1.0f, 0);
  for (Vertex& v : ps.scene.vertices) v.uv = glm::vec2(0.5f * (v.position.x + 1.0f), 0.5f);
  if (occluder) add_quad(ps.scene, glm::vec3(0, 0, 0.5f), ps.occluder_half, 0);
  PunctualLight pl;
  pl.type = type;
  pl.position = ps.light;
  pl.intensity = ps.intensity;
  pl.direction = type == PunctualLight::Type::Spot ? ps.spot_dir : ps.sun_dir;
  pl.inner_cone = ps.inner;
  pl.outer_cone = ps.outer;
  ps.scene.lights.push_back(pl);
  Camera cam;
  cam.position = glm::vec3(0.0f, -1.6f, 2.2f);
  cam.forward = glm::normalize(-cam.position);
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 0, 1)), cam.forward));
  cam.yfov = 0.9f;
  ps.scene.cameras.push_back(cam);
  return ps;
}

// Expected radiance at the plane point x seen from the camera, or a negative
// value where the test makes no claim (edges, penumbra, the occluder itself).
float expected(const PlaneScene& ps, glm::vec3 x, glm::vec3 cam_pos, int channel) {
  if (std::abs(x.x) > 0.9f || std::abs(x.y) > 0.9f) return -1.0f;
  if (ps.occluder) {
    // Where the light ray crosses z = 0.5, relative to the occluder square.
    const glm::vec3 toward = ps.type == PunctualLight::Type::Directional ? x - ps.sun_dir : ps.light;
    const float t = (0.5f - x.z) / (toward.z - x.z);
    const glm::vec3 q = x + t * (toward - x);
    const float m = std::max(std::abs(q.x), std::abs(q.y)) - ps.occluder_half;
    if (std::abs(m) < 0.02f) return -1.0f;  // within ~2 shadow texels of the edge
    // The camera ray must not hit the occluder.
    const float tc = (0.5f - x.z) / (cam_pos.z - x.z);
    const glm::vec3 qc = x + tc * (cam_pos - x);
    if (std::max(std::abs(qc.x), std::abs(qc.y)) < ps.occluder_half + 0.02f) return -1.0f;
    if (m < 0.0f) return 0.0f;
  }
  const glm::vec3 d = ps.light - x;
  glm::vec3 wi = glm::normalize(d);
  float falloff = 1.0f / glm::dot(d, d);
  if (ps.type == PunctualLight::Type::Directional) {
    wi = -ps.sun_dir;
    falloff = 1.0f;
  } else if (ps.type == PunctualLight::Type::Spot) {
    // glTF's angular attenuation; claims only inside the inner cone and
    // outside the outer one.
    const float angle = std::acos(glm::dot(ps.spot_dir, -wi));
    if (std::abs(angle - ps.inner) < 0.03f || (angle > ps.inner && std::abs(angle - ps.outer) < 0.03f))
      return -1.0f;
    if (angle > ps.inner && angle < ps.outer) return -1.0f;
    if (angle >= ps.outer) return 0.0f;
  }
  const glm::vec3 wo = glm::normalize(cam_pos - x);
  const Material& mat = ps.scene.materials[0];
  glm::vec3 base(mat.base_color);
  if (ps.textured) {
    const float ax = std::abs(x.x);
    if (ax < 0.27f || ax > 0.73f) return -1.0f;  // where texels blend
    base = x.x < 0.0f ? ps.texel_left : ps.texel_right;
  }
  shader::BrdfParams bp = shader::make_brdf_params(base, mat.metallic,
                                                   mat.roughness, 0.0f, mat.ior, mat.specular,
                                                   mat.specular_color);
  shader::Frame fr = shader::make_frame(glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), 1.0f, 0.0f);
  const glm::vec3 f = shader::brdf_eval(bp, fr, wo, wi);
  return f[channel] * ps.intensity * wi.z * falloff;
}

void check_against_analytic(bool occluder, PunctualLight::Type type = PunctualLight::Type::Point,
                            bool textured = false) {
  auto ctx = test::make_test_context();
  PlaneScene ps = make_plane_scene(occluder, type, textured);
  RenderSettings s;
  s.width = 64;
  s.height = 64;
  s.quiet = true;
  const RenderResult r = test::render_as(*ctx, ps.scene, s, Method::Direct);
  ASSERT_EQ(r.image.count_nonfinite(), 0u);
  const Camera& cam = ps.scene.cameras[0];
  int checked = 0, shadowed = 0;
  test::for_each_plane_pixel(cam, s.width, s.height, [&](int px, int py, glm::vec3 x, glm::vec3) {
      for (int c = 0; c < 3; ++c) {
        const float e = expected(ps, x, cam.position, c);
        if (e < 0.0f) continue;
        const float got = r.image.at(px, py)[c];
        // Float32 shading: a relative 1e-3 covers interpolation and rounding.
        // A texture's sRGB decode may also be off by half an 8-bit step
        // (Vulkan's conversion precision), relative to the decoded value.
        float tol = 1e-3f;
        if (textured) tol += srgb_half_step_relative(x.x < 0.0f ? left_srgb[c] : right_srgb[c]);
        EXPECT_NEAR(got, e, tol * e + 1e-6f) << "pixel " << px << "," << py << " channel " << c;
        ++checked;
        if (e == 0.0f) ++shadowed;
      }
    });
  EXPECT_GT(checked, textured ? 3 * 300 : 3 * 900);
  if (occluder) {
    EXPECT_GT(shadowed, 3 * 25);
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace

TEST(DirectRender, PointLightOverPlaneMatchesAnalytic) { check_against_analytic(false); }

TEST(DirectRender, OccluderCastsAHardShadow) { check_against_analytic(true); }

TEST(DirectRender, SpotLightFollowsGltfConeFalloff) {
  check_against_analytic(false, PunctualLight::Type::Spot);
}

// The orthographic shadow map of a directional light.
TEST(DirectRender, DirectionalLightWithShadow) {
  check_against_analytic(true, PunctualLight::Type::Directional);
}

// Base-colour textures are sRGB-decoded and follow TEXCOORD_0.
TEST(DirectRender, TexturedBaseColour) { check_against_analytic(false, PunctualLight::Type::Point, true); }

// Supersampling averages jittered samples: in a smooth region the mean over
// spp agrees with the one-sample image (the exact linear function averages
// to its centre value).
TEST(DirectRender, SupersamplingPreservesSmoothRadiance) {
  auto ctx = test::make_test_context();
  PlaneScene ps = make_plane_scene(false);
  RenderSettings s;
  s.width = 32;
  s.height = 32;
  s.quiet = true;
  const RenderResult one = test::render_as(*ctx, ps.scene, s, Method::Direct);
  s.spp = 8;
  const RenderResult many = test::render_as(*ctx, ps.scene, s, Method::Direct);
  const float a = one.image.at(16, 16)[0], b = many.image.at(16, 16)[0];
  EXPECT_GT(a, 0.0f);
  EXPECT_NEAR(b, a, 0.02f * a);
  EXPECT_EQ(ctx->validation_messages(), 0);
}
