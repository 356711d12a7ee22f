// The extremes suite (issue 8, docs/method.md section 9): each case renders with
// the non-finite guard on (every stage must report zero NaN/Inf values) and
// checks the behaviour documented in the README's robustness section:
// radiance independent of scene scale, linear in light power, sane at
// vanishing and scene-sized radii, mirror to rough and fully anisotropic
// surfaces, grazing views and a camera inside geometry, degenerate triangles
// and zero normals, one light and a million, 1x1 and 8192-wide images.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/metrics.h"
#include "host/path_tracer.h"
#include "host/ray_scene.h"
#include "render/many_light.h"
#include "render/path_tracer_settings.h"
#include "scene/builtin.h"
#include "scene/camera.h"
#include "scene/gltf_loader.h"
#include "support/gpu.h"
#include "support/image_stats.h"

namespace vsl {
namespace {

using vsl::test::mean_luminance;

RenderSettings small(Method m, int w = 40, int h = 40) {
  RenderSettings s;
  s.method = m;
  s.width = w;
  s.height = h;
  s.lights = 2000;
  s.rows = 32;
  s.cols = 32;
  s.area_samples = 16;
  s.shadow_resolution = 128;
  s.light_shadow_resolution = 64;
  s.quiet = true;
  s.check = true;
  return s;
}

class Extremes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ctx_ = test::make_test_context().release(); }
  static void TearDownTestSuite() {
    // The README's robustness table quotes this line.
    std::printf("Extremes: %d renders, %zu non-finite values\n", renders_, nonfinite_);
    delete ctx_;
    ctx_ = nullptr;
  }
  void TearDown() override { EXPECT_EQ(ctx_->validation_messages(), 0); }

  // Renders with --check semantics: every stage clean, the image finite.
  static Image render_checked(const Scene& scene, const RenderSettings& s) {
    RenderResult r;
    if (s.method == Method::Pt) {
      const RayScene rays(scene);
      r.image = path_trace(scene, rays, path_tracer_options(s)).image;
    } else {
      r = render(*ctx_, scene, s);
      EXPECT_FALSE(r.stats.nonfinite.empty());
      for (const auto& [stage, n] : r.stats.nonfinite) EXPECT_EQ(n, 0u) << "stage " << stage;
    }
    ++renders_;
    nonfinite_ += r.image.count_nonfinite();
    for (const auto& [stage, n] : r.stats.nonfinite) nonfinite_ += n;
    EXPECT_EQ(r.image.count_nonfinite(), 0u) << method_name(s.method);
    EXPECT_EQ(r.image.width, s.width);
    EXPECT_EQ(r.image.height, s.height);
    return r.image;
  }
  static Context* ctx_;
  static int renders_;
  static std::size_t nonfinite_;
};
Context* Extremes::ctx_ = nullptr;
int Extremes::renders_ = 0;
std::size_t Extremes::nonfinite_ = 0;

const Method kAll[] = {Method::Vsl, Method::VplClamped, Method::Direct, Method::Pt};

Scene scaled(Scene s, float k) {
  for (auto& v : s.vertices) v.position *= k;
  for (auto& c : s.cameras) c.position *= k, c.znear *= k;
  for (auto& l : s.lights) l.position *= k, l.intensity *= k * k;  // the same irradiance
  s.bounds.lo *= k;
  s.bounds.hi *= k;
  return s;
}

Scene brighter(Scene s, float k) {
  for (auto& m : s.materials) m.emission *= k;
  for (auto& l : s.lights) l.intensity *= k;
  return s;
}


Image scaled_image(Image img, double k) {
  for (float& v : img.rgba) v = float(v * k);
  return img;
}

TEST_F(Extremes, RadianceIsIndependentOfSceneScale) {
  const Scene base = load_scene("cornell");
  for (Method m : {Method::Vsl, Method::Direct, Method::Pt}) {
    RenderSettings s = small(m);
    s.spp = m == Method::Pt ? 64 : 1;
    const Image ref = render_checked(base, s);
    for (float k : {1e-3f, 1e4f}) {
      const Image img = render_checked(scaled(base, k), s);
      const Metrics e = compare_images(img, ref);
      // The same light paths up to float rounding of the positions; what
      // differs is the rare path that rounding turns the other way.
      EXPECT_NEAR(e.luminance_ratio, 1.0, 0.02) << method_name(m) << " at scale " << k;
      EXPECT_LT(e.relmse, m == Method::Pt ? 0.05 : 0.01) << method_name(m) << " at scale " << k;
    }
  }
}

TEST_F(Extremes, ImagesAreLinearInLightPower) {
  const Scene base = load_scene("cornell-glossy");
  for (Method m : {Method::Vsl, Method::Vpl, Method::Direct, Method::Pt}) {
    RenderSettings s = small(m);
    s.spp = m == Method::Pt ? 4 : 1;
    const Image ref = render_checked(base, s);
    for (float k : {1e-6f, 1e6f}) {
      const Image img = scaled_image(render_checked(brighter(base, k), s), 1.0 / k);
      const Metrics e = compare_images(img, ref);
      EXPECT_NEAR(e.luminance_ratio, 1.0, 1e-4) << method_name(m) << " x" << k;
      EXPECT_LT(e.relmse, 1e-6) << method_name(m) << " x" << k;
    }
  }
  // The clamp is absolute (in radiance units), so clamped VPLs are not
  // linear: brighter scenes lose a larger share, never more than all of it.
  RenderSettings s = small(Method::VplClamped);
  const double base_lum = mean_luminance(render_checked(base, s));
  const double bright = mean_luminance(render_checked(brighter(base, 1e6f), s)) / 1e6;
  EXPECT_LE(bright, base_lum * 1.0001);
  EXPECT_GT(bright, 0.0);
}

TEST_F(Extremes, RadiusFromVanishingToSceneSized) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s = small(Method::Vsl);
  const double ref = mean_luminance(render_checked(scene, s));
  s.radius_scale = 1e-6f;  // VPLs in all but name
  const double tiny = mean_luminance(render_checked(scene, s));
  s.radius_scale = 1e3f;  // spheres far larger than the box: light spreads past the walls
  const double huge = mean_luminance(render_checked(scene, s));
  EXPECT_NEAR(tiny / ref, 1.0, 0.25);
  EXPECT_GT(huge, 0.0);
  EXPECT_LT(huge, ref * 1.05);  // spreading loses light, never makes it
}

TEST_F(Extremes, RoughnessFromMirrorToRough) {
  for (float rough : {0.0f, 1e-4f, 0.02f, 0.5f, 1.0f})
    for (float metal : {0.0f, 1.0f}) {
      Scene scene = load_scene("cornell-glossy");
      for (auto& m : scene.materials)
        if (!m.emissive()) m.roughness = rough, m.metallic = metal;
      for (Method m : kAll) {
        RenderSettings s = small(m, 24, 24);
        SCOPED_TRACE(std::string(method_name(m)) + " roughness " + std::to_string(rough));
        render_checked(scene, s);
      }
    }
}

TEST_F(Extremes, FullAnisotropyInEveryDirection) {
  for (float rotation : {0.0f, 1.5707964f, -1.5707964f, 3.1415927f}) {
    Scene scene = load_scene("tableau");
    for (auto& m : scene.materials)
      if (!m.emissive()) m.anisotropy_strength = 1.0f, m.anisotropy_rotation = rotation, m.roughness = 0.3f;
    for (Method m : kAll) {
      SCOPED_TRACE(std::string(method_name(m)) + " rotation " + std::to_string(rotation));
      render_checked(scene, small(m, 24, 24));
    }
  }
}

TEST_F(Extremes, GrazingViewsAndACameraInsideGeometry) {
  const Scene base = load_scene("cornell");
  const Bounds b = base.bounds;
  const glm::vec3 c = b.center();
  // Level with the floor, looking along it: every visible floor pixel is grazing.
  Scene grazing = base;
  grazing.cameras.assign(1, look_at_camera({c.x, b.lo.y + 1e-4f * (b.hi.y - b.lo.y), b.hi.z - 0.01f},
                                           {c.x, b.lo.y, b.lo.z}, {0, 1, 0}, 0.8f));
  // Inside the tall block (its centre is inside the box's back-left quarter).
  Scene inside = base;
  inside.cameras.assign(1, look_at_camera({c.x - 0.18f * (b.hi.x - b.lo.x), b.lo.y + 0.2f * (b.hi.y - b.lo.y),
                                           c.z - 0.1f * (b.hi.z - b.lo.z)},
                                          c, {0, 1, 0}, 0.8f));
  // Below the floor, looking up through it.
  Scene below = base;
  below.cameras.assign(1, look_at_camera({c.x, b.lo.y - 0.5f, c.z}, c, {0, 0, -1}, 0.8f));
  for (const Scene* s : {&grazing, &inside, &below})
    for (Method m : kAll) {
      SCOPED_TRACE(method_name(m));
      render_checked(*s, small(m, 24, 24));
    }
}

TEST_F(Extremes, DegenerateTrianglesAndZeroNormals) {
  // Zero-area, collinear and 1e-20-sized triangles; vertices with zero normals.
  const Scene scene = load_gltf(std::string(VSL_TEST_DATA) + "/degenerate.gltf");
  for (const Vertex& v : scene.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  for (Method m : kAll) {
    SCOPED_TRACE(method_name(m));
    const Image img = render_checked(scene, small(m, 32, 32));
    EXPECT_GT(mean_luminance(img), 0.0);
  }
}

TEST_F(Extremes, OneLightAndAMillion) {
  const Scene scene = load_scene("cornell-glossy");
  RenderSettings s = small(Method::Vsl, 16, 16);
  s.lights = 1;
  render_checked(scene, s);
  s.method = Method::VplClamped;
  render_checked(scene, s);
  // A million lights: 122 MiB of light records, near lavapipe's 128 MiB
  // storage-buffer limit; rows batch under it.
  s.method = Method::Vsl;
  s.lights = 1000000;
  s.rows = 8;
  s.cols = 16;
  const Image img = render_checked(scene, s);
  EXPECT_GT(mean_luminance(img), 0.0);
}

TEST_F(Extremes, OnePixelAnd8192Wide) {
  const Scene scene = load_scene("cornell-glossy");
  for (Method m : kAll) {
    SCOPED_TRACE(method_name(m));
    RenderSettings px = small(m, 1, 1);
    px.spp = m == Method::Pt ? 64 : 1;  // one path alone may well carry nothing
    const Image one = render_checked(scene, px);
    EXPECT_GT(mean_luminance(one), 0.0);
    RenderSettings wide = small(m, 8192, 2);
    wide.rows = 16;
    render_checked(scene, wide);
  }
}

}  // namespace
}  // namespace vsl
