// The raster camera (view-projection with jitter) and the CPU ray camera map
// image points identically, so CPU and GPU renders compare pixel for pixel.
#include <gtest/gtest.h>

#include "core/sampling.h"
#include "scene/camera.h"

using namespace vsl;

TEST(Camera, RayAndRasterAgree) {
  Camera cam;
  cam.position = glm::vec3(0.3f, -0.2f, 2.0f);
  cam.forward = glm::normalize(glm::vec3(-0.1f, 0.05f, -1.0f));
  cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::vec3(0, 1, 0)), cam.forward));
  cam.yfov = 0.7f;
  const int W = 64, H = 48;
  const glm::vec2 jitters[] = {{0.5f, 0.5f}, {0.1f, 0.8f}, {0.9f, 0.25f}};
  for (glm::vec2 j : jitters) {
    const glm::mat4 vp = camera_view_proj(cam, W, H, j);
    for (int py : {0, 13, 47})
      for (int px : {0, 31, 63}) {
        glm::vec3 o, d;
        camera_ray(cam, W, H, px + j.x, py + j.y, o, d);
        const glm::vec4 clip = vp * glm::vec4(o + 3.0f * d, 1.0f);
        // The rasterizer samples at pixel centres: the point must land there.
        const float sx = (clip.x / clip.w * 0.5f + 0.5f) * W;
        const float sy = (clip.y / clip.w * 0.5f + 0.5f) * H;
        EXPECT_NEAR(sx, px + 0.5f, 1e-3f);
        EXPECT_NEAR(sy, py + 0.5f, 1e-3f);
        EXPECT_GT(clip.z / clip.w, 0.0f);
        EXPECT_LT(clip.z / clip.w, 1.0f);
      }
  }
}

TEST(Camera, ImageTopIsUp) {
  Camera cam;  // at the origin looking down -Z, +Y up
  glm::vec3 o, d;
  camera_ray(cam, 10, 10, 5.0f, 0.0f, o, d);
  EXPECT_GT(d.y, 0.0f);
  camera_ray(cam, 10, 10, 0.0f, 5.0f, o, d);
  EXPECT_LT(d.x, 0.0f);
}

TEST(Camera, JitterIsInsideThePixelAndCentredForOneSample) {
  EXPECT_EQ(pixel_jitter(0, 1, 5), glm::vec2(0.5f));
  for (uint32_t i = 0; i < 64; ++i) {
    const glm::vec2 j = pixel_jitter(i, 64, 5);
    EXPECT_GE(j.x, 0.0f);
    EXPECT_LT(j.x, 1.0f);
    EXPECT_GE(j.y, 0.0f);
    EXPECT_LT(j.y, 1.0f);
  }
  // The sequence fills the pixel: every quadrant gets about a quarter.
  int q[4] = {0, 0, 0, 0};
  for (uint32_t i = 0; i < 256; ++i) {
    const glm::vec2 j = pixel_jitter(i, 256, 9);
    q[(j.x >= 0.5f) + 2 * (j.y >= 0.5f)]++;
  }
  for (int c : q) EXPECT_NEAR(c, 64, 6);
}
