// Built-in scene names and resolution, and the shipped assets when present.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "scene/builtin.h"
#include "scene/gltf_test_util.h"

namespace vsl {
namespace {

namespace fs = std::filesystem;

// Points VSL_ASSETS somewhere for one test and restores it afterwards.
class AssetDir {
 public:
  explicit AssetDir(const char* value) {
    if (const char* old = std::getenv("VSL_ASSETS")) old_ = old, had_ = true;
    if (value) setenv("VSL_ASSETS", value, 1);
    else unsetenv("VSL_ASSETS");
  }
  ~AssetDir() {
    if (had_) setenv("VSL_ASSETS", old_.c_str(), 1);
    else unsetenv("VSL_ASSETS");
  }

 private:
  std::string old_;
  bool had_ = false;
};

fs::path fake_assets() {
  const fs::path dir = gltf_test::temp_dir() / "assets";
  fs::create_directories(dir);
  for (const char* n : {"zeta.gltf", "alpha.gltf"}) fs::copy_file(gltf_test::data_path("hierarchy.gltf"), dir / n, fs::copy_options::overwrite_existing);
  gltf_test::write_temp("assets/notes.txt", {'x'});
  return dir;
}

TEST(Builtin, NamesAreTheSortedGltfFilesOfTheAssetDir) {
  const fs::path dir = fake_assets();
  const AssetDir env(dir.c_str());
  EXPECT_EQ(builtin_scene_names(), (std::vector<std::string>{"alpha", "zeta"}));
  EXPECT_EQ(resolve_scene("alpha"), (dir / "alpha.gltf").string());
}

TEST(Builtin, PathsPassThrough) {
  const AssetDir env(fake_assets().c_str());
  const std::string file = gltf_test::data_path("lights.gltf");
  EXPECT_EQ(resolve_scene(file), file);
  EXPECT_EQ(resolve_scene("nowhere/missing.glb"), "nowhere/missing.glb");  // load_gltf reports it
  EXPECT_EQ(resolve_scene("UPPER.GLTF"), "UPPER.GLTF");
}

TEST(Builtin, UnknownNameListsTheBuiltins) {
  const AssetDir env(fake_assets().c_str());
  try {
    resolve_scene("foo");
    FAIL() << "resolved";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown scene 'foo' (built-in: alpha, zeta)");
  }
}

TEST(Builtin, LoadSceneKeepsTheGivenName) {
  const AssetDir env(fake_assets().c_str());
  const Scene s = load_scene("zeta");
  EXPECT_EQ(s.source, "zeta");
  EXPECT_EQ(s.triangle_count(), 3u);
}

class ShippedAsset : public testing::TestWithParam<const char*> {};

TEST_P(ShippedAsset, LoadsByName) {
  const AssetDir env(nullptr);  // the compiled-in VSL_ASSET_DIR
  const std::string name = GetParam();
  if (!fs::exists(fs::path(VSL_ASSET_DIR) / (name + ".gltf"))) GTEST_SKIP() << name << ".gltf not shipped yet";
  const Scene s = load_scene(name);
  EXPECT_EQ(s.source, name);
  EXPECT_GT(s.triangle_count(), 0u);
  EXPECT_LE(s.triangle_count(), 10000u) << "keep the shipped scenes small";
  EXPECT_TRUE(!emissive_triangles(s).empty() || !s.lights.empty()) << "no light source";
  ASSERT_FALSE(s.cameras.empty());
  EXPECT_TRUE(s.cameras[0].from_file);
}

INSTANTIATE_TEST_SUITE_P(Assets, ShippedAsset, testing::Values("cornell", "cornell-glossy", "tableau", "hall", "furnace"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// Loads a shipped scene, or skips when the asset is not there.
#define LOAD_SHIPPED(var, name)                                                                    \
  const AssetDir env(nullptr);                                                                     \
  if (!fs::exists(fs::path(VSL_ASSET_DIR) / name ".gltf")) GTEST_SKIP() << name ".gltf not shipped"; \
  const Scene var = load_scene(name)

const Material* find_material(const Scene& s, const std::string& name) {
  for (const Material& m : s.materials)
    if (m.name == name) return &m;
  return nullptr;
}

// The spot is the only source, and aimed away from what the camera sees:
// tools/make_scenes.py checks by ray casting that its cone lands on the room
// (tableau) or on the panel behind the camera (hall).
void expect_one_hidden_spot(const Scene& s) {
  ASSERT_FALSE(s.cameras.empty());
  for (int a = 0; a < 3; ++a) {  // a closed room: the camera is inside
    EXPECT_GT(s.cameras[0].position[a], s.bounds.lo[a]) << "axis " << a;
    EXPECT_LT(s.cameras[0].position[a], s.bounds.hi[a]) << "axis " << a;
  }
  EXPECT_TRUE(emissive_triangles(s).empty()) << "the camera must see no emitter";
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, PunctualLight::Type::Spot);
  EXPECT_GT(s.lights[0].intensity, 0.0f);
  EXPECT_LT(glm::dot(s.lights[0].direction, s.cameras.at(0).forward), 0.9f) << "the spot follows the camera's view";
}

TEST(ShippedScenes, TableauIsBrushedMetalLitByABounce) {
  LOAD_SHIPPED(s, "tableau");
  expect_one_hidden_spot(s);
  EXPECT_GT(s.lights[0].direction.y, 0.0f) << "aimed up, at the ceiling";
  EXPECT_TRUE(s.any_anisotropy());
  int brushed = 0;
  for (const Material& m : s.materials)
    if (m.anisotropic()) {
      ++brushed;
      EXPECT_EQ(m.metallic, 1.0f) << m.name;
      EXPECT_NEAR(m.anisotropy_strength, 0.8f, 1e-6f) << m.name;
    }
  EXPECT_EQ(brushed, 4);  // table top, vase, sphere, bowl
  // The brushing runs around the turned shapes (TANGENT given) and along the
  // table top's edges (tangents derived from TEXCOORD_0): always horizontal.
  bool along_x = false, along_z = false;
  for (const Primitive& p : s.primitives) {
    if (!s.materials[std::size_t(p.material)].anisotropic()) continue;
    for (std::uint32_t i = p.first_index; i < p.first_index + p.index_count; ++i) {
      const glm::vec4 t = s.vertices[s.indices[i]].tangent;
      ASSERT_LT(std::abs(t.y), 1e-3f) << "vertex " << s.indices[i];
      along_x |= std::abs(t.x) > 0.99f;
      along_z |= std::abs(t.z) > 0.99f;
    }
  }
  EXPECT_TRUE(along_x && along_z);
}

TEST(ShippedScenes, HallPanelsHaveNoDiffusePart) {
  LOAD_SHIPPED(s, "hall");
  expect_one_hidden_spot(s);
  for (const char* name : {"stainless", "brass", "steel"}) {
    const Material* m = find_material(s, name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_EQ(m->metallic, 1.0f) << name;
    EXPECT_GE(m->roughness, 0.2f) << name;
    EXPECT_LE(m->roughness, 0.35f) << name;
  }
}

TEST(ShippedScenes, FurnaceIsAClosedLambertEmitterAroundTheCamera) {
  LOAD_SHIPPED(s, "furnace");
  ASSERT_EQ(s.materials.size(), 1u);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.base_color, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(m.metallic, 0.0f);
  EXPECT_EQ(m.roughness, 1.0f);
  EXPECT_EQ(m.specular, 0.0f);  // KHR_materials_specular: exactly Lambert
  EXPECT_EQ(m.emission, glm::vec3(0.5f));
  EXPECT_TRUE(m.double_sided);
  EXPECT_TRUE(s.lights.empty());
  EXPECT_EQ(emissive_triangles(s).size(), s.triangle_count());
  const glm::vec3 eye = s.cameras.at(0).position;
  EXPECT_LT(glm::length(eye), 1e-6f);
  for (std::size_t t = 0; t < s.triangle_count(); ++t) {
    const Vertex& a = s.vertices[s.indices[3 * t]];
    const Vertex& b = s.vertices[s.indices[3 * t + 1]];
    const Vertex& c = s.vertices[s.indices[3 * t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    const glm::vec3 mid = (a.position + b.position + c.position) / 3.0f;
    ASSERT_LT(glm::dot(n, mid - eye), 0.0f) << "triangle " << t << " faces outward";
    EXPECT_GT(glm::dot(n, a.normal), 0.9999f) << "triangle " << t << ": normals are the facet's";
    EXPECT_NEAR(glm::length(a.position), 1.0f, 1e-5f);
  }
}

}  // namespace
}  // namespace vsl
