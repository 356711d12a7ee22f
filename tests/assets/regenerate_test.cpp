// The committed assets must be exactly what tools/make_scenes.py writes, so
// nobody edits a generated scene by hand or changes the script without
// regenerating; and every shipped .gltf must come from the script.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <stdlib.h>

namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::set<std::string> gltf_names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".gltf") names.insert(e.path().filename().string());
  return names;
}

TEST(Assets, CommittedScenesMatchTheGenerator) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 not found";

  std::string tmpl = (fs::temp_directory_path() / "vsl-assets-XXXXXX").string();
  ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
  const fs::path out = tmpl;
  const fs::path src = VSL_SOURCE_DIR;
  const std::string cmd =
      "python3 '" + (src / "tools/make_scenes.py").string() + "' '" + out.string() + "' > /dev/null";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;

  const std::set<std::string> generated = gltf_names(out), committed = gltf_names(src / "assets");
  for (const char* name : {"cornell.gltf", "cornell-glossy.gltf", "tableau.gltf", "hall.gltf", "furnace.gltf"})
    EXPECT_TRUE(generated.count(name)) << "tools/make_scenes.py no longer writes " << name;
  for (const std::string& name : committed)
    EXPECT_TRUE(generated.count(name)) << "assets/" << name << " is not written by tools/make_scenes.py";
  for (const std::string& name : generated) {
    const std::string text = read_bytes(out / name);
    EXPECT_FALSE(text.empty()) << name;
    // Byte comparison, not EXPECT_EQ: a mismatch would print kilobytes of base64.
    EXPECT_TRUE(text == read_bytes(src / "assets" / name))
        << "assets/" << name << " differs from tools/make_scenes.py output (or is missing); rerun the script";
  }
  fs::remove_all(out);
}

}  // namespace
