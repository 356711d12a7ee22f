// The malformed corpus (tests/data/malformed, written by tests/data/make_gltf.py):
// each file must be refused with one line naming the file and the object.
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "scene/gltf_test_util.h"

namespace vsl {
namespace {

struct Case {
  const char* file;
  const char* object;  // the offending object, as the message names it
  const char* what;    // a word of the complaint
};

// Readable parameter in test logs instead of raw bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

const Case kCases[] = {
    {"not_gltf.gltf", "file", "not a glTF file"},
    {"not_gltf.txt", "file", "expected .gltf or .glb"},
    {"empty.gltf", "file", "empty file"},
    {"truncated_json.gltf", "JSON", "parse error"},
    {"no_asset.gltf", "asset", "asset.version"},
    {"bad_version.gltf", "asset", "1.0"},
    {"bufferview_overrun.gltf", "bufferView 1", "range [36, 4036) exceeds buffer 0 (length 78)"},
    {"bufferview_offset_overflow.gltf", "bufferView 0", "overflows"},
    {"negative_offset.gltf", "bufferView 0", "negative"},
    {"accessor_overrun.gltf", "accessor 0", "range [0, 4800) exceeds bufferView 0 (length 36)"},
    {"accessor_count_overflow.gltf", "accessor 0", "overflows"},
    {"accessor_offset_overflow.gltf", "accessor 0", "overflows"},
    {"stride_too_small.gltf", "accessor 0", "smaller than the element size"},
    {"index_out_of_range.gltf", "mesh 0 primitive 0", "index 7"},
    {"bad_node_mesh.gltf", "node 0", "mesh 5 out of range"},
    {"bad_node_camera.gltf", "node 0", "camera 0 out of range"},
    {"bad_child.gltf", "node 0", "child 7 out of range"},
    {"bad_scene_node.gltf", "scene 0", "node 3 out of range"},
    {"bad_default_scene.gltf", "scene", "default scene 2"},
    {"bad_material_ref.gltf", "mesh 0 primitive 0", "material 3 out of range"},
    {"bad_accessor_bufferview.gltf", "accessor 0", "bufferView 9 out of range"},
    {"bad_bufferview_buffer.gltf", "bufferView 0", "buffer 2 out of range"},
    {"bad_texture_source.gltf", "texture 0", "source 4 out of range"},
    {"bad_material_texture.gltf", "material 0", "baseColorTexture index 2"},
    {"bad_light_ref.gltf", "node 0", "KHR_lights_punctual"},
    {"big_integer.gltf", "node 0", "4294967296"},
    {"node_cycle.gltf", "node 1", "cycle"},
    {"self_child.gltf", "node 0", "own child"},
    {"two_parents.gltf", "node 2", "two parents"},
    {"root_with_parent.gltf", "node 1", "child of node 0"},
    {"inf_translation.gltf", "node 0", "translation[0]"},
    {"inf_roughness.gltf", "material 0", "roughnessFactor"},
    {"huge_translation.gltf", "node 0", "translation"},
    {"zero_quaternion.gltf", "node 0", "quaternion has zero length"},
    {"matrix_size.gltf", "node 0", "matrix has 15 numbers"},
    {"nan_position.gltf", "accessor 0", "non-finite POSITION"},
    {"nan_normal.gltf", "accessor 1", "non-finite NORMAL"},
    {"missing_bin.gltf", "buffer 0", "'does_not_exist.bin' not found"},
    {"bin_size_mismatch.gltf", "buffer 0", "is 36 bytes, byteLength is 78"},
    {"data_uri_size_mismatch.gltf", "buffer 0", "data URI holds 78 bytes"},
    {"no_uri_buffer.gltf", "buffer 0", "no uri"},
    {"zero_length_buffer.gltf", "buffer 0", "at least 1"},
    {"unsupported_extension.gltf", "extensionsRequired", "KHR_texture_basisu"},
    {"wrong_component_type.gltf", "accessor 0", "POSITION of mesh 0 primitive 0 must be float VEC3"},
    {"wrong_accessor_type.gltf", "accessor 0", "float VEC2"},
    {"invalid_component_type.gltf", "accessor 0", "componentType 5128"},
    {"wrong_index_type.gltf", "accessor 2", "indices"},
    {"count_mismatch.gltf", "mesh 0 primitive 0", "elements"},
    {"texcoord_not_normalized.gltf", "accessor 3", "TEXCOORD_0"},
    {"bad_mode.gltf", "mesh 0 primitive 0", "LINES"},
    {"sparse.gltf", "accessor 0", "sparse"},
    {"not_multiple_of_3.gltf", "mesh 0 primitive 0", "multiple of 3"},
    {"missing_attributes.gltf", "mesh 0 primitive 0", "attributes"},
    {"roughness_range.gltf", "material 0", "roughnessFactor 1.5"},
    {"anisotropy_range.gltf", "material 0", "anisotropyStrength"},
    {"base_color_range.gltf", "material 0", "baseColorFactor[3]"},
    {"texcoord2.gltf", "material 0", "baseColorTexture uses TEXCOORD_2"},
    {"bad_png.gltf", "image 0", "not a PNG or JPEG"},
    {"corrupt_png.gltf", "tinygltf", "image[0]"},
    {"huge_png.gltf", "image 0", "100000x100000 pixels exceed the limit"},
    {"huge_jpeg.gltf", "image 0", "60000x60000 pixels exceed the limit"},
    {"image_bufferview_overrun.gltf", "image 0", "bufferView 3"},
    {"bad_camera.gltf", "camera 0", "yfov"},
    {"bad_ortho_camera.gltf", "camera 0", "xmag"},
    {"degenerate_camera_node.gltf", "node 1", "degenerate"},
    {"bad_light_intensity.gltf", "light 0", "intensity"},
    {"bad_light_type.gltf", "light 0", "area"},
    {"bad_spot_cone.gltf", "light 0", "cone"},
    {"deep_extras.gltf", "node 0", "nested deeper"},
    {"draco_corrupt.gltf", "mesh 0 primitive 0", "KHR_draco_mesh_compression: bufferView 0: Draco:"},
    {"draco_bad_view.gltf", "mesh 0 primitive 0", "bufferView 9 out of range"},
    {"draco_unknown_attribute.gltf", "mesh 0 primitive 0", "TEXCOORD_0 is not an attribute of the primitive"},
    {"meshopt_corrupt.gltf", "bufferView 0", "EXT_meshopt_compression: the compressed data is corrupt"},
    {"meshopt_bad_stride.gltf", "bufferView 0", "byteStride divisible by 4"},
    {"meshopt_length_mismatch.gltf", "bufferView 0", "is not the bufferView's byteLength"},
    {"meshopt_bad_mode.gltf", "bufferView 0", "mode must be ATTRIBUTES, TRIANGLES or INDICES"},
    {"meshopt_placeholder_read.gltf", "bufferView 0", "reads buffer 1, which has no uri"},
    {"quantized_undeclared.gltf", "accessor 3", "KHR_mesh_quantization allows it, but the file does not declare it"},
    {"quantized_unnormalized_normal.gltf", "accessor 3", "NORMAL of mesh 0 primitive 0 must be VEC3 of float or normalized"},
};

class Malformed : public testing::TestWithParam<Case> {};

TEST_P(Malformed, IsRefusedWithOneLineNamingFileAndObject) {
  const Case& c = GetParam();
  const std::string path = gltf_test::data_path(std::string("malformed/") + c.file);
  const std::string msg = gltf_test::load_error(path);
  ASSERT_FALSE(msg.empty()) << c.file << " loaded";
  EXPECT_EQ(msg.rfind(path + ": " + c.object + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Case>& info) {
                           std::string n = info.param.file;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

// A file added to the corpus without a row here would go untested.
TEST(MalformedCorpus, EveryFileHasACase) {
  std::set<std::string> known;
  for (const Case& c : kCases) known.insert(c.file);
  for (const auto& e : std::filesystem::directory_iterator(gltf_test::data_path("malformed")))
    EXPECT_TRUE(known.count(e.path().filename().string())) << e.path();
}

TEST(MalformedCorpus, MissingFile) {
  const std::string path = gltf_test::data_path("malformed/does_not_exist.gltf");
  const std::string msg = gltf_test::load_error(path);
  EXPECT_EQ(msg, path + ": file: file not found");
}

TEST(MalformedCorpus, DirectoryIsNotAFile) {
  const std::string path = gltf_test::data_path("malformed");
  EXPECT_NE(gltf_test::load_error(path).find("not a regular file"), std::string::npos);
}

}  // namespace
}  // namespace vsl
