// GLB containers built at run time (valid, lenient and broken), and a
// mutation sweep: no input may do anything but load or throw vsl::Error.
#include <gtest/gtest.h>

#include <cctype>
#include <functional>
#include <random>

#include "scene/gltf_test_util.h"

namespace vsl {
namespace {

using gltf_test::Bytes;

Bytes good_glb() { return gltf_test::make_glb(gltf_test::triangle_glb_json(), gltf_test::triangle_bin()); }

TEST(Glb, ValidLoads) {
  const Scene s = load_gltf(gltf_test::write_temp("good.glb", good_glb()));
  EXPECT_EQ(s.triangle_count(), 1u);
  EXPECT_EQ(s.vertices[1].position, glm::vec3(1, 0, 0));
}

// The committed binary seeds (tests/data/make_gltf.py writes both forms):
// the GLB loads to exactly what its .gltf twin loads to.
TEST(Glb, CommittedSeedsMatchTheirGltfTwins) {
  const Scene a = load_gltf(gltf_test::data_path("degenerate.glb"));
  const Scene b = load_gltf(gltf_test::data_path("degenerate.gltf"));
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.indices, b.indices);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
  EXPECT_EQ(a.materials.size(), b.materials.size());
  EXPECT_EQ(a.cameras.size(), 1u);
  EXPECT_EQ(load_gltf(gltf_test::data_path("triangle.glb")).triangle_count(), 1u);
}

TEST(Glb, UnpaddedChunksLoad) {  // the spec asks for padding; tinygltf insists, we do not
  const Bytes b = gltf_test::make_glb(gltf_test::triangle_glb_json(), gltf_test::triangle_bin(), false);
  ASSERT_NE(b.size() % 4, 0u);
  EXPECT_EQ(load_gltf(gltf_test::write_temp("unpadded.glb", b)).triangle_count(), 1u);
}

TEST(Glb, NulPaddedJsonLoads) {
  const Bytes b = gltf_test::make_glb(gltf_test::triangle_glb_json() + std::string(3, '\0'), gltf_test::triangle_bin());
  EXPECT_EQ(load_gltf(gltf_test::write_temp("nul.glb", b)).triangle_count(), 1u);
}

TEST(Glb, UnknownTrailingChunkIsIgnored) {
  Bytes b = good_glb();
  gltf_test::put32(&b, 4);
  gltf_test::put32(&b, 0x12345678);
  gltf_test::put32(&b, 0);
  gltf_test::set32(&b, 8, std::uint32_t(b.size()));
  EXPECT_EQ(load_gltf(gltf_test::write_temp("extra_chunk.glb", b)).triangle_count(), 1u);
}

TEST(Glb, ContentDecidesTheContainer) {  // a GLB named .gltf still loads
  EXPECT_EQ(load_gltf(gltf_test::write_temp("binary.gltf", good_glb())).triangle_count(), 1u);
}

struct BadGlb {
  const char* name;
  std::function<Bytes()> make;
  const char* object;
  const char* what;
};

Bytes edited(std::function<void(Bytes*)> edit) {
  Bytes b = good_glb();
  edit(&b);
  return b;
}

const std::size_t kBinHeader = 20 + ((gltf_test::triangle_glb_json().size() + 3) & ~std::size_t(3));

const BadGlb kBad[] = {
    {"bad_magic", [] { return edited([](Bytes* b) { (*b)[0] = 'x'; }); }, "GLB", "bad magic"},
    {"version1", [] { return edited([](Bytes* b) { gltf_test::set32(b, 4, 1); }); }, "GLB", "version 1"},
    {"truncated", [] { return edited([](Bytes* b) { b->resize(b->size() - 10); }); }, "GLB",
     "does not match the file size"},
    {"short", [] { return edited([](Bytes* b) { b->resize(8); }); }, "GLB", "truncated header"},
    {"json_overrun", [] { return edited([](Bytes* b) { gltf_test::set32(b, 12, 100000); }); }, "GLB",
     "chunk 0: length 100000"},
    {"chunk0_not_json", [] { return edited([](Bytes* b) { gltf_test::set32(b, 16, gltf_test::kBin); }); }, "GLB",
     "chunk 0 is not JSON"},
    {"chunk1_not_bin", [] { return edited([](Bytes* b) { gltf_test::set32(b, kBinHeader + 4, gltf_test::kJson); }); },
     "GLB", "chunk 1 is not BIN"},
    // tinygltf's own bound misses the 8-byte chunk header: it would read past the end.
    {"bin_overrun_by_header", [] { return edited([](Bytes* b) { gltf_test::set32(b, kBinHeader, 40 + 8); }); },
     "GLB", "chunk 1: length 48"},
    {"no_json_chunk", [] { return edited([](Bytes* b) { b->resize(12); gltf_test::set32(b, 8, 12); }); }, "GLB",
     "no JSON chunk"},
    {"truncated_json", [] { return gltf_test::make_glb(gltf_test::triangle_glb_json().substr(0, 50), gltf_test::triangle_bin()); },
     "JSON", "parse error"},
    {"buffer_exceeds_bin", [] { return gltf_test::make_glb(gltf_test::triangle_glb_json(400), gltf_test::triangle_bin()); },
     "buffer 0", "exceeds the GLB BIN chunk (40 bytes)"},
    {"no_bin_chunk", [] { return gltf_test::make_glb(gltf_test::triangle_glb_json(), {}); }, "buffer 0",
     "exceeds the GLB BIN chunk (0 bytes)"},
    // Content decides: JSON named .glb is read as JSON, where buffer 0 needs a uri.
    {"json_as_glb", [] { const std::string j = gltf_test::triangle_glb_json(); return Bytes(j.begin(), j.end()); },
     "buffer 0", "no uri"},
    {"text_as_glb", [] { return Bytes{'h', 'e', 'l', 'l', 'o'}; }, "GLB", "bad magic"},
};

TEST(Glb, BrokenContainersAreRefused) {
  for (const BadGlb& c : kBad) {
    const std::string path = gltf_test::write_temp(std::string(c.name) + ".glb", c.make());
    const std::string msg = gltf_test::load_error(path);
    EXPECT_EQ(msg.rfind(path + ": " + c.object + ":", 0), 0u) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << c.name << ": " << msg;
  }
}

// Loads or refuses with a one-line vsl::Error: anything else fails the test
// (and a crash or sanitizer report ends it).
void expect_handled(const std::string& path, const std::string& what) {
  try {
    load_gltf(path);
  } catch (const vsl::Error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << what << ": " << msg;
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << what << ": " << msg;
  }
}

TEST(Robustness, EveryTruncationOfAGlb) {
  const Bytes full = good_glb();
  for (std::size_t n = 0; n < full.size(); ++n) {
    Bytes b(full.begin(), full.begin() + std::ptrdiff_t(n));
    if (b.size() >= 12) gltf_test::set32(&b, 8, std::uint32_t(n));  // get past the length check
    expect_handled(gltf_test::write_temp("cut.glb", b), "cut at " + std::to_string(n));
  }
}

TEST(Robustness, RandomByteMutations) {
  std::mt19937 rng(1234);
  const std::pair<const char*, Bytes> seeds[] = {
      {"m.glb", good_glb()},
      {"m.gltf", gltf_test::read_bytes(gltf_test::data_path("textured.gltf"))},
      {"m.gltf", gltf_test::read_bytes(gltf_test::data_path("lights.gltf"))},
      {"m.gltf", gltf_test::read_bytes(gltf_test::data_path("hierarchy.gltf"))},
  };
  const char kDigits[] = "0123456789-.e";
  for (const auto& [name, seed] : seeds) {
    ASSERT_FALSE(seed.empty());
    for (int iter = 0; iter < 400; ++iter) {
      Bytes b = seed;
      const int edits = 1 + int(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const std::size_t at = rng() % b.size();
        // Numbers are where the interesting damage is; sometimes hit anything.
        if (rng() % 3 == 0) b[at] = static_cast<unsigned char>(rng());
        else if (std::isdigit(b[at])) b[at] = static_cast<unsigned char>(kDigits[rng() % 13]);
      }
      expect_handled(gltf_test::write_temp(name, b), std::string(name) + " iteration " + std::to_string(iter));
    }
  }
}

}  // namespace
}  // namespace vsl
