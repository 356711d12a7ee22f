// The committed assets must be exactly what tools/make_scenes.py writes, so
// nobody edits a generated scene by hand or changes the script without
// regenerating.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <stdlib.h>

namespace {

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(Assets, CommittedScenesMatchTheGenerator) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 not found";

  std::string tmpl = (std::filesystem::temp_directory_path() / "vsl-assets-XXXXXX").string();
  ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
  const std::filesystem::path out = tmpl;
  const std::filesystem::path src = VSL_SOURCE_DIR;
  const std::string cmd =
      "python3 '" + (src / "tools/make_scenes.py").string() + "' '" + out.string() + "' > /dev/null";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;

  for (const char* name : {"cornell.gltf", "cornell-glossy.gltf"}) {
    const std::string generated = read_bytes(out / name);
    EXPECT_FALSE(generated.empty()) << name;
    // Byte comparison, not EXPECT_EQ: a mismatch would print 13 kB of base64.
    EXPECT_TRUE(generated == read_bytes(src / "assets" / name))
        << "assets/" << name << " differs from tools/make_scenes.py output; rerun the script";
  }
  std::filesystem::remove_all(out);
}

}  // namespace
