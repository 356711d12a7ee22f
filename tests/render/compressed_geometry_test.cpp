// Compressed and quantized geometry (issue 13): one scene written by the
// Draco and meshoptimizer encoders and by hand-quantization
// (tests/support/compressed_gltf.h) loads to the plain file's triangles,
// within each encoding's quantization step, and renders the same picture.
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "core/error.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "support/compressed_gltf.h"
#include "support/gpu.h"
#include "support/render_as.h"

using namespace vsl;
using test::Encoding;

namespace {

std::filesystem::path scratch() {
  static const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("vsl_compressed_" + std::to_string(::getpid()));
  return dir;
}

struct Cleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(scratch(), ec);
  }
};
const auto* const cleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

const Scene& loaded(Encoding e) {
  static std::map<Encoding, Scene> cache;
  auto it = cache.find(e);
  if (it == cache.end()) it = cache.emplace(e, load_gltf(test::write_compressed_scene(scratch(), e))).first;
  return it->second;
}

// The largest error an encoding's quantization allows, per attribute (world
// units for positions). Steps: the sphere spans 1, the floor 3.
struct Tolerance {
  float position, normal, uv, color, tangent;
};

Tolerance tolerance(Encoding e) {
  const float eps = 2e-6f;                        // float rounding of the node transform
  const float color8 = 0.5f / 255.0f + eps;       // colours are stored as bytes by all but plain/meshopt floats
  const float sqrt3 = 1.7320508f;
  switch (e) {
    case Encoding::Plain:
    case Encoding::MeshoptFloat:
      return {eps, eps, eps, eps, eps};
    case Encoding::DracoLossless:
      return {eps, eps, eps, color8, eps};
    case Encoding::Quantized:
      // Half a 16-bit step per component; byte normals: half of 1/127 per
      // component; unnormalized byte UVs are exact (0 or 1).
      return {std::max(0.5f / 65535.0f, 0.5f * 1.5f / 32767.0f) * sqrt3 + eps, 0.5f / 127.0f * sqrt3 + eps,
              0.5f / 65535.0f + eps, color8, 0.5f / 127.0f * sqrt3 + eps};
    case Encoding::MeshoptQuantized:
      // Octahedral 8-bit normals: a step of 2/127 in each of two coordinates
      // of the octahedron, which is at most about twice that on the sphere.
      return {std::max(0.5f / 65535.0f, 0.5f * 1.5f / 32767.0f) * sqrt3 + eps, 2.0f * 2.0f / 127.0f,
              std::ldexp(1.0f, -15) + eps, color8, 0.5f / 127.0f * sqrt3 + eps};
    case Encoding::DracoQuantized:
      // 14-bit positions over the larger extent (3), 10-bit octahedral normals, 12-bit UVs.
      return {0.5f * 3.0f / 16383.0f * sqrt3 + eps, 2.0f * 2.0f / 1023.0f, 0.5f / 4095.0f + eps, color8,
              0.5f / 1023.0f * 2.0f + eps};
  }
  return {};
}

// A vertex's key for matching: position and UV (seam and pole vertices share
// a position but not a UV).
float distance(const Vertex& a, const Vertex& b) {
  return glm::length(a.position - b.position) + glm::length(a.uv - b.uv);
}

class Compressed : public ::testing::TestWithParam<Encoding> {};

// Every triangle of the encoded file is a triangle of the plain file, with
// the same winding and material, and every attribute within the tolerance.
TEST_P(Compressed, LoadsThePlainTrianglesWithinTheQuantizationStep) {
  const Scene& plain = loaded(Encoding::Plain);
  const Scene& s = loaded(GetParam());
  const Tolerance tol = tolerance(GetParam());
  ASSERT_EQ(s.primitives.size(), plain.primitives.size());
  ASSERT_EQ(s.indices.size(), plain.indices.size());
  float worst[5] = {0, 0, 0, 0, 0};
  std::multiset<std::array<std::uint32_t, 4>> want, got;
  for (const Primitive& p : plain.primitives)
    for (std::uint32_t t = 0; t < p.index_count; t += 3) {
      std::array<std::uint32_t, 3> c = {plain.indices[p.first_index + t], plain.indices[p.first_index + t + 1],
                                        plain.indices[p.first_index + t + 2]};
      std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // keeps the winding
      want.insert({c[0], c[1], c[2], std::uint32_t(p.material)});
    }
  for (const Primitive& p : s.primitives)
    for (std::uint32_t t = 0; t < p.index_count; t += 3) {
      std::array<std::uint32_t, 3> c{};
      for (int k = 0; k < 3; ++k) {
        const Vertex& v = s.vertices[s.indices[p.first_index + t + std::uint32_t(k)]];
        std::uint32_t best = 0;
        for (std::uint32_t i = 1; i < plain.vertices.size(); ++i)
          if (distance(v, plain.vertices[i]) < distance(v, plain.vertices[best])) best = i;
        const Vertex& w = plain.vertices[best];
        ASSERT_LT(distance(v, w), 1e-3f) << "no plain vertex near " << v.position.x << "," << v.position.y << ","
                                         << v.position.z;
        worst[0] = std::max(worst[0], glm::length(v.position - w.position));
        worst[1] = std::max(worst[1], glm::length(v.normal - w.normal));
        worst[2] = std::max(worst[2], std::max(std::fabs(v.uv.x - w.uv.x), std::fabs(v.uv.y - w.uv.y)));
        for (int j = 0; j < 4; ++j) worst[3] = std::max(worst[3], std::fabs(v.color[j] - w.color[j]));
        // Only the floor's tangents come from the file; the sphere's are
        // generated, and ill-defined at its poles.
        if (p.material == 1) {
          worst[4] = std::max(worst[4], glm::length(glm::vec3(v.tangent) - glm::vec3(w.tangent)));
          EXPECT_EQ(v.tangent.w, w.tangent.w);
        }
        c[std::size_t(k)] = best;
      }
      std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
      got.insert({c[0], c[1], c[2], std::uint32_t(p.material)});
    }
  EXPECT_TRUE(got == want) << "the triangles (or their winding) differ";
  EXPECT_LE(worst[0], tol.position);
  EXPECT_LE(worst[1], tol.normal);
  EXPECT_LE(worst[2], tol.uv);
  EXPECT_LE(worst[3], tol.color);
  EXPECT_LE(worst[4], tol.tangent);
  ::testing::Test::RecordProperty("errors", vsl::cat(worst[0], " ", worst[1], " ", worst[2], " ", worst[3], " ", worst[4]));
}

// The direct renderer's image of the encoded file against the plain file's:
// the mean absolute difference relative to the mean. Normals tilted by at
// most tol.normal change the (rough, 0.45) lobe's shading by about that
// fraction, byte colours (mean about 0.5) by tol.color / 0.5; twice each
// leaves room, and 1e-4 covers reordered triangles.
TEST_P(Compressed, RendersThePlainFilesImage) {
  auto ctx = test::make_test_context();
  RenderSettings rs;
  rs.width = 96;
  rs.height = 72;
  rs.quiet = true;
  const Image a = test::render_as(*ctx, loaded(Encoding::Plain), rs, Method::Direct).image;
  const Image b = test::render_as(*ctx, loaded(GetParam()), rs, Method::Direct).image;
  double diff = 0.0, mean = 0.0;
  for (int y = 0; y < rs.height; ++y)
    for (int x = 0; x < rs.width; ++x)
      for (int c = 0; c < 3; ++c) {
        diff += std::fabs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
        mean += double(a.at(x, y)[c]);
      }
  ASSERT_GT(mean, 0.0);
  const double rel = diff / mean;
  const Tolerance tol = tolerance(GetParam());
  EXPECT_LE(rel, 2.0 * double(tol.normal) + 2.0 * double(tol.color) / 0.5 + 1e-4) << "relative mean difference";
  ::testing::Test::RecordProperty("relative_difference", vsl::cat(rel));
  EXPECT_EQ(ctx->validation_messages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Encodings, Compressed,
                         ::testing::Values(Encoding::Quantized, Encoding::MeshoptQuantized, Encoding::MeshoptFloat,
                                           Encoding::DracoLossless, Encoding::DracoQuantized),
                         [](const auto& info) { return std::string(test::encoding_name(info.param)); });

}  // namespace
