// Shadow-view culling is conservative: it drops only clusters the view
// cannot see, so culled and unculled renders are the same image, bit for
// bit (the same triangles reach every map; only the draws differ).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "render/many_light.h"
#include "render/shadow_clusters.h"
#include "scene/builtin.h"
#include "scene/subdivide.h"
#include "shared/shadow.h"
#include "support/adversarial_scenes.h"
#include "support/gpu.h"

namespace vsl {
namespace {

// Every vertex that projects inside a view's frustum belongs to a cluster
// the view keeps; and the test does cull (most clusters of a finely split
// scene are outside any one face).
TEST(ShadowCull, KeepsEveryClusterWithAVertexInTheView) {
  Scene scene = load_scene("tableau");
  subdivide(scene, 40000);
  const ShadowClusters sc = build_shadow_clusters(scene, 0.0f, 64);
  ASSERT_GT(sc.clusters.size(), 100u);
  std::size_t tris = 0;
  for (const ShadowCluster& c : sc.clusters) tris += c.index_count / 3;
  EXPECT_EQ(tris, scene.triangle_count());
  Pcg32 rng(7, 1);
  std::size_t kept = 0, tested = 0;
  for (int trial = 0; trial < 40; ++trial) {
    shader::GpuLight L{};
    const glm::vec3 lo = scene.bounds.lo, hi = scene.bounds.hi;
    const glm::vec3 p = lo + (hi - lo) * glm::vec3(rng.uniform(), rng.uniform(), rng.uniform());
    const bool hemi = trial % 2 == 1;
    glm::vec3 n = glm::normalize(glm::vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    L.position = glm::vec4(p, float(hemi ? LIGHT_HEMI : LIGHT_POINT));
    L.axis = glm::vec4(n, 0.0f);
    L.shadow = glm::vec4(0.0f, 1e-6f, 10.0f, 0.0f);
    for (uint32_t face = 0; face < (hemi ? 5u : 6u); ++face)
      for (const ShadowCluster& c : sc.clusters) {
        const bool in = cluster_in_view(c, L, face);
        kept += in, ++tested;
        if (in) continue;
        for (uint32_t k = c.first_index; k < c.first_index + c.index_count; ++k) {
          const glm::vec3 q = shader::shadow_local(L, sc.vertices[sc.indices[k]].position - glm::vec3(L.position));
          const glm::vec4 clip = shader::cube_face_clip(q, int(face), 1e-6f);
          const bool inside = clip.w > 1e-6f && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w &&
                              (!hemi || q.z >= 0.0f);
          ASSERT_FALSE(inside) << "trial " << trial << " face " << face << ": a culled cluster has a vertex in view";
        }
      }
  }
  std::printf("clusters kept per view: %.3f\n", double(kept) / double(tested));
  EXPECT_LT(double(kept) / double(tested), 0.5);
}

TEST(ShadowCull, CulledRendersAreTheUnculledImage) {
  auto ctx = test::make_test_context();
  Scene tessellated = load_scene("tableau");
  subdivide(tessellated, 30000);
  const Scene cornell = load_scene("cornell-glossy"), sun = test::sun_room_scene();
  struct Case {
    const char* name;
    const Scene* scene;
    Method method;
  };
  for (const Case& c : {Case{"cornell-glossy vsl", &cornell, Method::Vsl}, Case{"cornell-glossy direct", &cornell, Method::Direct},
                        Case{"tableau 30k vsl", &tessellated, Method::Vsl}, Case{"sun room vpl", &sun, Method::Vpl}}) {
    RenderSettings s;
    s.quiet = true;
    s.width = s.height = 40;
    s.lights = 2000;
    s.rows = 64;
    s.cols = 64;
    s.method = c.method;
    s.light_shadow_resolution = 64;
    s.shadow_resolution = 128;
    const RenderResult culled = render(*ctx, *c.scene, s);
    s.shadow_cull = false;
    const RenderResult all = render(*ctx, *c.scene, s);
    ASSERT_EQ(culled.image.rgba.size(), all.image.rgba.size());
    std::size_t differ = 0;
    double sum = 0.0;
    for (std::size_t i = 0; i < all.image.rgba.size(); ++i) {
      differ += culled.image.rgba[i] != all.image.rgba[i];
      sum += all.image.rgba[i];
    }
    EXPECT_GT(sum, 0.0) << c.name;
    EXPECT_EQ(differ, 0u) << c.name;
    EXPECT_LT(culled.stats.shadow_triangles, all.stats.shadow_triangles) << c.name;
    std::printf("%s: shadow triangles %llu culled, %llu all\n", c.name, (unsigned long long)culled.stats.shadow_triangles,
                (unsigned long long)all.stats.shadow_triangles);
  }
  EXPECT_EQ(ctx->validation_messages(), 0);
}

// The default simplification (1e-4 of the scene's extent) collapses the
// split planes back towards the original triangles, and the image barely
// moves: its relMSE against the full geometry is far below the method's
// own error (docs/consistency.md: ~0.04).
TEST(ShadowCull, SimplifiedShadowGeometryKeepsTheImage) {
  auto ctx = test::make_test_context();
  Scene scene = load_scene("tableau");
  const std::size_t original = scene.triangle_count();
  subdivide(scene, 30000);
  RenderSettings s;
  s.quiet = true;
  s.width = s.height = 48;
  s.lights = 2000;
  s.rows = 64;
  s.cols = 64;
  s.light_shadow_resolution = 128;
  ASSERT_GT(s.shadow_simplify, 0.0f);
  const RenderResult simple = render(*ctx, scene, s);
  const ShadowClusters sc = build_shadow_clusters(scene, s.shadow_simplify);
  s.shadow_simplify = 0.0f;
  const RenderResult full = render(*ctx, scene, s);
  const std::size_t kept = sc.shadow_indices.size() / 3;
  std::printf("shadow triangles: %zu of %zu (the scene before splitting had %zu)\n", kept, scene.triangle_count(), original);
  EXPECT_LT(kept, scene.triangle_count() / 2);
  EXPECT_LT(simple.stats.shadow_triangles, full.stats.shadow_triangles / 2);
  double se = 0.0, ref = 0.0;
  for (std::size_t i = 0; i < full.image.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      const double d = double(simple.image.rgba[i + c]) - full.image.rgba[i + c];
      se += d * d;
      ref += double(full.image.rgba[i + c]) * full.image.rgba[i + c];
    }
  ASSERT_GT(ref, 0.0);
  std::printf("image: relative squared error against the full shadow geometry %.2e\n", se / ref);
  EXPECT_LT(se / ref, 1e-3);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
