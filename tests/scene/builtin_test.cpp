// Built-in scene names and resolution, and the shipped assets when present.
#include <gtest/gtest.h>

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
  EXPECT_FALSE(emissive_triangles(s).empty());
  ASSERT_FALSE(s.cameras.empty());
  EXPECT_TRUE(s.cameras[0].from_file);
}

INSTANTIATE_TEST_SUITE_P(Assets, ShippedAsset, testing::Values("cornell", "cornell-glossy"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace vsl
