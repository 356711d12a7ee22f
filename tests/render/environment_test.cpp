// Light from the environment (issue 13): a convex diffuse object of albedo a
// under a uniform sky of radiance L reads a L everywhere on it (it sees the
// sky over its whole hemisphere and nothing else), and L around it, from
// the path tracer, the direct renderer and the VSLs; the environment map's
// sampling against its pdf.
#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/image.h"
#include "host/analytic_scenes.h"
#include "host/path_tracer.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "scene/camera.h"
#include "support/gpu.h"

using namespace vsl;

namespace {

// pbrt's furnace sphere turned inside out: front faces outward, seen from
// outside, under a uniform sky.
Scene sphere_under_sky(float albedo, glm::vec3 sky) {
  Scene s = test::furnace_scene(albedo, 0.0f, 3);
  for (std::size_t i = 0; i < s.indices.size(); i += 3) std::swap(s.indices[i + 1], s.indices[i + 2]);
  for (Vertex& v : s.vertices) v.normal = -v.normal;
  s.materials[0].double_sided = false;
  s.cameras[0] = look_at_camera({0.0f, 0.4f, 3.2f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 0.75f);
  s.environment = Environment::uniform(sky);
  return s;
}

// Pixels whose centre ray hits the unit sphere well inside its outline.
bool on_sphere(const Camera& cam, int w, int h, int x, int y) {
  glm::vec3 o, d;
  camera_ray(cam, w, h, x + 0.5f, y + 0.5f, o, d);
  const float b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
  return b * b - c > 0.05f;  // clear of the tessellated silhouette
}

bool off_sphere(const Camera& cam, int w, int h, int x, int y) {
  glm::vec3 o, d;
  camera_ray(cam, w, h, x + 0.5f, y + 0.5f, o, d);
  const float b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
  return b * b - c < -0.05f;
}

void expect_sky_and_sphere(const char* what, const Image& img, const Scene& s, glm::vec3 sky, float albedo,
                           double tol_sphere) {
  const Camera& cam = s.cameras[0];
  double on = 0.0, off = 0.0;
  int n_on = 0, n_off = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (on_sphere(cam, img.width, img.height, x, y)) on += img.at(x, y)[1], ++n_on;
      if (off_sphere(cam, img.width, img.height, x, y)) off += img.at(x, y)[1], ++n_off;
    }
  ASSERT_GT(n_on, 50);
  ASSERT_GT(n_off, 50);
  std::printf("%s: sphere %.4f (expected %.4f), sky %.4f (expected %.4f)\n", what, on / n_on, albedo * sky.y,
              off / n_off, sky.y);
  EXPECT_NEAR(on / n_on, albedo * sky.y, tol_sphere * albedo * sky.y) << what;
  EXPECT_NEAR(off / n_off, sky.y, 1e-5) << what;
}

}  // namespace

TEST(Environment, ConvexObjectUnderAUniformSkyReadsAlbedoTimesSky) {
  const glm::vec3 sky(0.8f, 1.2f, 0.6f);
  const float albedo = 0.6f;
  const Scene s = sphere_under_sky(albedo, sky);
  RenderSettings rs;
  rs.width = rs.height = 32;
  rs.quiet = true;
  const RayScene rays(s);
  PathTracerOptions po = path_tracer_options(rs);
  po.spp = 256;
  po.pixel_positions = 1;
  expect_sky_and_sphere("path tracer", path_trace(s, rays, po).image, s, sky, albedo, 0.01);
  auto ctx = test::make_test_context();
  rs.method = Method::Direct;
  rs.env_samples = 256;
  expect_sky_and_sphere("direct", render(*ctx, s, rs).image, s, sky, albedo, 0.03);
  rs.method = Method::Vsl;
  rs.lights = 3000;
  expect_sky_and_sphere("vsl", render(*ctx, s, rs).image, s, sky, albedo, 0.05);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

namespace {

// A 32 x 16 map: a dim blue sky, a bright warm patch up and toward +X, a
// dark ground.
Image test_map() {
  Image img(32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) {
      float* p = img.at(x, y);
      glm::vec3 c = y < 8 ? glm::vec3(0.2f, 0.3f, 0.6f) : glm::vec3(0.05f, 0.04f, 0.03f);
      if (x >= 22 && x <= 25 && y >= 3 && y <= 5) c = glm::vec3(30.0f, 25.0f, 18.0f);
      p[0] = c.x, p[1] = c.y, p[2] = c.z;
    }
  return img;
}

std::string write_map(const std::string& name) {
  const std::string path = testing::TempDir() + name;
  write_exr(path, test_map());
  return path;
}

}  // namespace

// The map's importance sampling: every sample's pdf is the pdf() of its
// direction, the pdf integrates to 1 over the sphere, and L / pdf averages
// to the map's integral.
TEST(Environment, MapSamplingMatchesItsPdf) {
  const Environment env = Environment::from_file(write_map("env_sampling.exr"), 0.4f);
  ASSERT_TRUE(env.present());
  ASSERT_FALSE(env.is_uniform());
  // The pdf over a fine grid of directions integrates to 1.
  double total = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double theta = (i + 0.5) / n * 3.14159265358979, phi = (j + 0.5) / (2 * n) * 6.28318530717959;
      const glm::vec3 d(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                        float(std::sin(theta) * std::sin(phi)));
      total += env.pdf(d) * std::sin(theta) * (3.14159265358979 / n) * (3.14159265358979 / n);
    }
  EXPECT_NEAR(total, 1.0, 0.01);
  glm::dvec3 estimate(0.0);
  const int m = 20000;
  for (int k = 0; k < m; ++k) {
    float pdf = 0.0f;
    const glm::vec3 d = env.sample(glm::vec2((k + 0.5f) / m, float(k * 0.6180339887 - std::floor(k * 0.6180339887))), pdf);
    ASSERT_GT(pdf, 0.0f);
    if (std::abs(d.y) < 0.999f) {  // (at the poles float d rounds)
      EXPECT_NEAR(pdf, env.pdf(d), 1e-3f * pdf);
    }
    estimate += glm::dvec3(env.radiance(d)) / double(pdf) / double(m);
  }
  const glm::dvec3 exact = env.integral();
  std::printf("environment map: integral %.4f, importance-sampled estimate %.4f\n", exact.x, estimate.x);
  EXPECT_NEAR(estimate.x / exact.x, 1.0, 0.01);
  EXPECT_NEAR(estimate.z / exact.z, 1.0, 0.01);
}

// Under the map, a convex Lambert sphere reads a / pi times the irradiance
// its normal sees, a sum over the map's texels; the path tracer and the
// direct renderer's beams both give it, and the sky around it is the map.
TEST(Environment, ConvexObjectUnderAMapReadsItsIrradiance) {
  const float albedo = 0.6f;
  Scene s = sphere_under_sky(albedo, glm::vec3(0.0f));
  s.environment = Environment::from_file(write_map("env_sphere.exr"), 0.0f);
  const Image map = test_map();
  auto irradiance_g = [&](glm::vec3 n) {
    double e = 0.0;
    for (int y = 0; y < map.height; ++y)
      for (int x = 0; x < map.width; ++x)
        for (int sy = 0; sy < 4; ++sy)
          for (int sx = 0; sx < 4; ++sx) {
            const double u = (x + (sx + 0.5) / 4) / map.width, v = (y + (sy + 0.5) / 4) / map.height;
            const double phi = (u - 0.5) * 6.28318530717959, theta = v * 3.14159265358979;
            const glm::vec3 d(float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)),
                              float(-std::sin(theta) * std::cos(phi)));
            const double dw = std::sin(theta) * (6.28318530717959 / map.width / 4) * (3.14159265358979 / map.height / 4);
            e += map.at(x, y)[1] * std::max(0.0f, glm::dot(n, d)) * dw;
          }
    return e;
  };
  const int W = 24;
  RenderSettings rs;
  rs.width = rs.height = W;
  rs.quiet = true;
  rs.max_depth = 1;
  const RayScene rays(s);
  PathTracerOptions po = path_tracer_options(rs);
  po.spp = 512;
  po.pixel_positions = 1;
  const Image pt = path_trace(s, rays, po).image;
  auto ctx = test::make_test_context();
  rs.method = Method::Direct;
  rs.env_samples = 1024;
  const Image direct = render(*ctx, s, rs).image;
  double sum_exact = 0.0, sum_pt = 0.0, sum_direct = 0.0;
  int n = 0;
  const Camera& cam = s.cameras[0];
  for (int y = 0; y < W; ++y)
    for (int x = 0; x < W; ++x) {
      if (!on_sphere(cam, W, W, x, y)) continue;
      glm::vec3 o, d;
      camera_ray(cam, W, W, x + 0.5f, y + 0.5f, o, d);
      const float b = glm::dot(o, d), c = glm::dot(o, o) - 1.0f;
      const glm::vec3 p = o + d * (-b - std::sqrt(b * b - c));
      sum_exact += albedo / 3.14159265 * irradiance_g(glm::normalize(p));
      sum_pt += pt.at(x, y)[1];
      sum_direct += direct.at(x, y)[1];
      ++n;
    }
  ASSERT_GT(n, 80);
  std::printf("sphere under the map: exact %.4f, path tracer %.4f, direct (1024 beams) %.4f\n", sum_exact / n,
              sum_pt / n, sum_direct / n);
  EXPECT_NEAR(sum_pt / sum_exact, 1.0, 0.03);  // the tessellated sphere against the smooth one
  EXPECT_NEAR(sum_direct / sum_exact, 1.0, 0.04);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// Bad environment input: a one-line error naming the file.
TEST(Environment, BadFilesAreRefused) {
  EXPECT_THROW(Environment::from_file("/nonexistent/sky.exr", 0.0f), Error);
  EXPECT_THROW(Environment::from_file(testing::TempDir() + "sky.png", 0.0f), Error);
  Image bad(2, 1);
  bad.at(1, 0)[0] = -1.0f;
  const std::string path = testing::TempDir() + "negative.exr";
  write_exr(path, bad);
  try {
    Environment::from_file(path, 0.0f);
    FAIL() << "negative radiance accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pixel (1, 0)"), std::string::npos) << e.what();
  }
}
