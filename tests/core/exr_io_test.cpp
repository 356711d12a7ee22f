#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>

#include <Imath/half.h>

#include "core/error.h"
#include "core/file_size_limit.h"
#include "core/image.h"
#include "core/temp_dir.h"

namespace vsl {
namespace {

using test::read_bytes;
using test::TempDir;
using test::write_bytes;

// Values that a lossy or half-precision path would alter.
Image awkward_image(int w, int h) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    img.rgba[i] = std::ldexp(float(i % 97) * 1.0001f + 0.123456789f, int(i % 41) - 20) *
                  (i % 3 ? 1.0f : -1.0f);
  img.rgba[0] = std::numeric_limits<float>::denorm_min();
  img.rgba[1] = std::numeric_limits<float>::max();
  img.rgba[2] = std::numeric_limits<float>::infinity();
  return img;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Exr, Float32RoundTripIsBitExactWithMetadata) {
  TempDir dir;
  const std::string path = dir / "img.exr";
  const Image img = awkward_image(13, 7);
  const Metadata meta = {{"vsl.spp", "64"}, {"vsl.scene", "assets/cornell glossy.gltf"}, {"comments", ""}};
  write_exr(path, img, meta, /*keep_alpha=*/true);

  Metadata back;
  const Image got = read_exr(path, &back);
  ASSERT_EQ(got.width, 13);
  ASSERT_EQ(got.height, 7);
  ASSERT_EQ(got.rgba.size(), img.rgba.size());
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    ASSERT_EQ(std::bit_cast<std::uint32_t>(got.rgba[i]), std::bit_cast<std::uint32_t>(img.rgba[i])) << i;
  Metadata sorted = meta;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(back, sorted);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"img.exr"});
}

TEST(Exr, AlphaIsDroppedUnlessKeptAndReadsAsOne) {
  TempDir dir;
  Image img = awkward_image(4, 3);
  write_exr(dir / "rgb.exr", img);
  const Image got = read_exr(dir / "rgb.exr");
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(got.at(x, y)[0], img.at(x, y)[0]);
      EXPECT_EQ(got.at(x, y)[3], 1.0f);
    }
}

TEST(Exr, ReadsHalfChannelsWithOffsetDataWindow) {
  TempDir dir;
  const std::string path = dir / "half.exr";
  const int w = 3, h = 2;
  std::vector<half> px(w * h * 3);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = half(0.25f * float(i) - 1.0f);  // exact in half
  {
    Imf::Header header(Imath::Box2i({0, 0}, {9, 9}), Imath::Box2i({5, 7}, {5 + w - 1, 7 + h - 1}));
    const char* names[] = {"R", "G", "B"};
    Imf::FrameBuffer fb;
    for (int c = 0; c < 3; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::HALF));
      fb.insert(names[c], Imf::Slice::Make(Imf::HALF, px.data() + c, header.dataWindow(),
                                           3 * sizeof(half), 3 * sizeof(half) * w));
    }
    Imf::OutputFile out(path.c_str(), header);
    out.setFrameBuffer(fb);
    out.writePixels(h);
  }
  const Image got = read_exr(path);
  ASSERT_EQ(got.width, w);
  ASSERT_EQ(got.height, h);
  for (int i = 0; i < w * h; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(got.rgba[4 * i + c], 0.25f * float(3 * i + c) - 1.0f);
    EXPECT_EQ(got.rgba[4 * i + 3], 1.0f);
  }
}

// A --crop tile: its data window inside the display window, read back
// where it was put (and the header as OpenEXR itself sees it).
TEST(Exr, WindowRoundTripsAsDataWindowInTheDisplayWindow) {
  TempDir dir;
  const std::string path = dir / "tile.exr";
  const Image img = awkward_image(5, 3);
  write_exr(path, img, {{"vsl:settings", "x"}}, false, ImageWindow{7, 2, 20, 10});
  {
    Imf::InputFile in(path.c_str());
    EXPECT_EQ(in.header().displayWindow(), Imath::Box2i({0, 0}, {19, 9}));
    EXPECT_EQ(in.header().dataWindow(), Imath::Box2i({7, 2}, {11, 4}));
  }
  ImageWindow w;
  const Image got = read_exr(path, nullptr, &w);
  EXPECT_EQ(w.x, 7);
  EXPECT_EQ(w.y, 2);
  EXPECT_EQ(w.full_width, 20);
  EXPECT_EQ(w.full_height, 10);
  ASSERT_EQ(got.width, 5);
  ASSERT_EQ(got.height, 3);
  for (std::size_t i = 0; i < img.rgba.size(); ++i)
    if (i % 4 != 3) EXPECT_EQ(std::bit_cast<std::uint32_t>(got.rgba[i]), std::bit_cast<std::uint32_t>(img.rgba[i]));
  // A whole image's window is itself.
  write_exr(path, img);
  read_exr(path, nullptr, &w);
  EXPECT_EQ(w.x, 0);
  EXPECT_EQ(w.full_width, 5);
  EXPECT_EQ(w.full_height, 3);
  // A window that does not fit is refused, naming the file.
  const std::string bad = dir / "bad.exr";
  EXPECT_NE(error_of([&] { write_exr(bad, img, {}, false, ImageWindow{16, 0, 20, 10}); }).find("bad.exr"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

TEST(Exr, ReadErrorsNameTheFile) {
  TempDir dir;
  const std::string missing = dir / "missing.exr";
  EXPECT_EQ(error_of([&] { read_exr(missing); }), missing + ": cannot open: No such file or directory");

  EXPECT_EQ(error_of([&] { read_exr(dir.path.string()); }), dir.path.string() + ": cannot open: is a directory");

  const std::string text = dir / "text.exr";
  write_bytes(text, "this is not an image\n");
  EXPECT_EQ(error_of([&] { read_exr(text); }), text + ": not an OpenEXR file");

  const std::string cut = dir / "cut.exr";
  write_exr(cut, awkward_image(64, 64));
  const std::string bytes = read_bytes(cut);
  write_bytes(cut, bytes.substr(0, bytes.size() / 2));
  const std::string msg = error_of([&] { read_exr(cut); });
  EXPECT_EQ(msg.rfind(cut + ": cannot read: ", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(Exr, WriteIntoMissingDirectoryThrowsAndCreatesNothing) {
  TempDir dir;
  const std::string path = dir / "nope/out.exr";
  EXPECT_EQ(error_of([&] { write_exr(path, Image(2, 2)); }),
            path + ": cannot write: No such file or directory");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Exr, FailedWritesNeverClobberTheExistingFile) {
  TempDir dir;
  const std::string path = dir / "out.exr";
  write_bytes(path, "previous render");

  Image bad(4, 4);
  bad.rgba.resize(10);  // inconsistent with 4x4
  EXPECT_EQ(error_of([&] { write_exr(path, bad); }).rfind(path + ": cannot write: ", 0), 0u);

  // A metadata name that clashes with a typed header attribute.
  const std::string msg = error_of([&] { write_exr(path, Image(4, 4), {{"compression", "none"}}); });
  EXPECT_EQ(msg.rfind(path + ": cannot write: ", 0), 0u) << msg;

  {  // The disk "fills up" part way through the pixels.
    test::FileSizeLimit limit(2048);
    const std::string full = error_of([&] { write_exr(path, awkward_image(256, 256)); });
    EXPECT_EQ(full.rfind(path + ": cannot write: ", 0), 0u) << full;
    EXPECT_NE(full.find("File too large"), std::string::npos) << full;  // EFBIG, from the stream
  }
  EXPECT_EQ(read_bytes(path), "previous render");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.exr"});
}

}  // namespace
}  // namespace vsl
