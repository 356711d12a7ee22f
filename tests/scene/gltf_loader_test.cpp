// Valid files (tests/data/*.gltf, written by tests/data/make_gltf.py): what
// the loader puts into the Scene.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/gltf_test_util.h"

namespace vsl {
namespace {

constexpr float kEps = 1e-5f;

Scene load(const char* name) { return load_gltf(gltf_test::data_path(name)); }

void expect_vec(const glm::vec3& got, const glm::vec3& want, const char* what = "") {
  EXPECT_NEAR(got.x, want.x, kEps) << what;
  EXPECT_NEAR(got.y, want.y, kEps) << what;
  EXPECT_NEAR(got.z, want.z, kEps) << what;
}

glm::vec3 corner(const Scene& s, std::uint32_t tri, int k) { return s.vertices[s.indices[3 * tri + k]].position; }

glm::vec3 face_normal(const Scene& s, std::uint32_t tri) {
  const glm::vec3 a = corner(s, tri, 0), b = corner(s, tri, 1), c = corner(s, tri, 2);
  return glm::normalize(glm::cross(b - a, c - a));
}

// Every vertex: finite unit normal, finite unit tangent orthogonal to it, w = +-1.
void expect_frames(const Scene& s) {
  for (const Vertex& v : s.vertices) {
    const glm::vec3 t(v.tangent);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, kEps);
    EXPECT_NEAR(glm::length(t), 1.0f, kEps);
    EXPECT_NEAR(glm::dot(v.normal, t), 0.0f, kEps);
    EXPECT_TRUE(v.tangent.w == 1.0f || v.tangent.w == -1.0f);
  }
}

TEST(GltfLoader, HierarchyComposesParentTimesChild) {
  const Scene s = load("hierarchy.gltf");
  ASSERT_EQ(s.triangle_count(), 3u);  // node 4 is not in the scene
  ASSERT_EQ(s.primitives.size(), 3u);
  // parent T(1,0,0) R(z, 90) S(2) * child T(0,1,0)
  expect_vec(corner(s, 0, 0), {-1, 0, 0});
  expect_vec(corner(s, 0, 1), {-1, 2, 0});
  expect_vec(corner(s, 0, 2), {-3, 0, 0});
  // column-major matrix with translation (0, 0, 5)
  expect_vec(corner(s, 1, 0), {0, 0, 5});
  expect_vec(corner(s, 1, 1), {1, 0, 5});
  expect_vec(corner(s, 1, 2), {0, 1, 5});
  expect_vec(s.bounds.lo, {-3, 0, 0});
  expect_vec(s.bounds.hi, {1, 2, 5});
  expect_frames(s);
}

TEST(GltfLoader, MirroredNodeKeepsFrontFacesCounterClockwise) {
  const Scene s = load("hierarchy.gltf");
  // Triangle 2 sits under scale (-1, 1, 1): the winding is flipped so the
  // geometric normal agrees with the (inverse-transpose) shading normal.
  for (std::uint32_t t = 0; t < s.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      EXPECT_GT(glm::dot(face_normal(s, t), s.vertices[s.indices[3 * t + k]].normal), 0.99f) << "triangle " << t;
  expect_vec(corner(s, 2, 1), {0, 1, 0});
  expect_vec(corner(s, 2, 2), {-1, 0, 0});
}

TEST(GltfLoader, MissingNormalsGiveFlatUnitNormals) {
  const Scene s = load("flat_normals.gltf");
  ASSERT_EQ(s.triangle_count(), 3u);
  EXPECT_EQ(s.vertices.size(), 9u);  // one vertex per corner
  const glm::vec3 want[3] = {{0, 0, 1}, {0, 1, 0}, {0, 0, 1}};  // the last is degenerate
  for (std::uint32_t t = 0; t < 3; ++t)
    for (int k = 0; k < 3; ++k) expect_vec(s.vertices[s.indices[3 * t + k]].normal, want[t]);
  expect_frames(s);  // the file's TANGENT (0,1,0) is ignored without NORMAL
}

TEST(GltfLoader, ZeroNormalsTakeTheirTrianglesNormal) {
  // degenerate.gltf: the floor and lamp have normals; the shards' are all
  // zero. The last shard has area: its corners take its face normal; the
  // zero-area and collinear ones can only fall back to +Z.
  const Scene s = load("degenerate.gltf");
  const std::uint32_t shards = 4;  // floor 2 + lamp 2 triangles before them
  for (int k = 0; k < 3; ++k) {
    expect_vec(s.vertices[s.indices[3 * (shards + 3) + k]].normal, face_normal(s, shards + 3), "shard with area");
    expect_vec(s.vertices[s.indices[3 * shards + k]].normal, {0, 0, 1}, "zero-area shard");
  }
  expect_vec(s.vertices[s.indices[0]].normal, {0, 1, 0}, "given normals are kept");
  expect_frames(s);
}

TEST(GltfLoader, AnisotropicMaterialGetsTangentsFromUVs) {
  const Scene s = load("anisotropic.gltf");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_FLOAT_EQ(s.materials[0].anisotropy_strength, 0.6f);
  EXPECT_FLOAT_EQ(s.materials[0].anisotropy_rotation, 0.5f);
  EXPECT_TRUE(s.any_anisotropy());
  ASSERT_EQ(s.primitives.size(), 3u);
  expect_frames(s);
  // The node turns 90 degrees about +Y: local +X (dP/du) -> world -Z, normal +Z -> +X.
  const Primitive& uv = s.primitives[0];
  for (std::uint32_t i = uv.first_index; i < uv.first_index + uv.index_count; ++i) {
    const Vertex& v = s.vertices[s.indices[i]];
    expect_vec(v.normal, {1, 0, 0});
    expect_vec(glm::vec3(v.tangent), {0, 0, -1});
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
}

TEST(GltfLoader, PunctualLights) {
  const Scene s = load("lights.gltf");
  ASSERT_EQ(s.lights.size(), 3u);
  const PunctualLight& point = s.lights[0];
  EXPECT_EQ(point.type, PunctualLight::Type::Point);
  EXPECT_EQ(point.name, "bulb");
  expect_vec(point.position, {1, 2, 3});
  expect_vec(point.color, {1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(point.intensity, 10.0f);  // an integer in the JSON
  const PunctualLight& spot = s.lights[1];
  EXPECT_EQ(spot.type, PunctualLight::Type::Spot);
  expect_vec(spot.position, {0, 5, 0});
  expect_vec(spot.direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(spot.inner_cone, 0.2f);
  EXPECT_FLOAT_EQ(spot.outer_cone, 0.6f);
  const PunctualLight& sun = s.lights[2];
  EXPECT_EQ(sun.type, PunctualLight::Type::Directional);
  expect_vec(sun.position, {0, 0, -2});  // parent turned 180 degrees about Y
  expect_vec(sun.direction, {0, 0, 1});
  EXPECT_FLOAT_EQ(sun.intensity, 3.5f);
}

TEST(GltfLoader, DefaultCameraWhenFileHasNone) {
  const Scene s = load("lights.gltf");
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_FALSE(s.cameras[0].from_file);
  expect_vec(s.cameras[0].forward, {0, 0, -1});
  EXPECT_GT(s.cameras[0].position.z, s.bounds.hi.z);
}

TEST(GltfLoader, MaterialFactorsAndEmissiveStrength) {
  const Scene s = load("camera_emissive.gltf");
  ASSERT_EQ(s.materials.size(), 2u);  // the file's, plus the default
  const Material& m = s.materials[0];
  EXPECT_EQ(m.name, "lamp");
  expect_vec(m.emission, {4, 2, 1});  // emissiveFactor * emissiveStrength 4
  EXPECT_FLOAT_EQ(m.base_color.x, 0.5f);
  EXPECT_FLOAT_EQ(m.base_color.y, 0.25f);
  EXPECT_FLOAT_EQ(m.metallic, 0.25f);
  EXPECT_FLOAT_EQ(m.roughness, 0.75f);
  EXPECT_FLOAT_EQ(m.ior, 1.45f);
  EXPECT_FLOAT_EQ(m.specular, 0.5f);
  expect_vec(m.specular_color, {0.9f, 0.8f, 0.7f});
  EXPECT_TRUE(m.double_sided);
  const Material& d = s.materials[1];  // glTF's default material
  EXPECT_EQ(d.base_color, glm::vec4(1.0f));
  EXPECT_EQ(d.metallic, 1.0f);
  EXPECT_EQ(d.roughness, 1.0f);
  EXPECT_FALSE(d.emissive());
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.primitives[0].material, 0);
  EXPECT_EQ(s.primitives[1].material, 1);
  EXPECT_EQ(emissive_triangles(s).size(), 1u);
}

TEST(GltfLoader, CameraFromNode) {
  const Scene s = load("camera_emissive.gltf");
  ASSERT_EQ(s.cameras.size(), 1u);  // the orthographic one is skipped
  const Camera& c = s.cameras[0];
  EXPECT_TRUE(c.from_file);
  EXPECT_EQ(c.name, "main");
  expect_vec(c.position, {0, 1, 5});
  expect_vec(c.forward, {-1, 0, 0});  // -Z turned 90 degrees about +Y
  expect_vec(c.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(c.yfov, 0.7f);
  EXPECT_FLOAT_EQ(c.znear, 0.1f);
  EXPECT_FLOAT_EQ(c.zfar, 100.0f);
}

TEST(GltfLoader, TexturedMaterialDecodesToRgba8) {
  const Scene s = load("textured.gltf");
  ASSERT_EQ(s.textures.size(), 1u);  // two textures share one image
  const Texture& t = s.textures[0];
  EXPECT_EQ(t.width, 2);
  EXPECT_EQ(t.height, 2);
  const std::vector<std::uint8_t> want = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  EXPECT_EQ(t.rgba8, want);  // RGB PNG expanded to RGBA
  EXPECT_EQ(s.materials[0].base_color_texture.texture, 0);
  EXPECT_EQ(s.materials[1].base_color_texture.texture, 0);
  EXPECT_TRUE(s.any_texture());
  // Normalized unsigned short UVs.
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.vertices[s.indices[1]].uv, glm::vec2(1, 0));
  EXPECT_EQ(s.vertices[s.indices[2]].uv, glm::vec2(0, 1));
  // The second primitive has no TEXCOORD_0 for its texture: a warning.
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("mesh 0 primitive 1: material 1's baseColorTexture reads TEXCOORD_0"),
            std::string::npos) << s.warnings[0];
  // The second primitive has no indices: sequential ones.
  const Primitive& p = s.primitives[1];
  EXPECT_EQ(p.index_count, 3u);
  for (std::uint32_t i = 0; i < 3; ++i) EXPECT_EQ(s.indices[p.first_index + i], 3 + i);
}

TEST(GltfLoader, ExternalBufferNextToTheFile) {
  const Scene s = load("external_bin.gltf");
  EXPECT_EQ(s.triangle_count(), 1u);
  expect_vec(s.vertices[0].normal, {0, 0, 1});
  EXPECT_EQ(s.source, gltf_test::data_path("external_bin.gltf"));
}

}  // namespace
}  // namespace vsl
