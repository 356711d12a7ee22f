// OpenEXR through its C++ API. Output goes through an Imf::OStream over an
// AtomicFile because Imf::OutputFile writes its line-offset table in its
// destructor and swallows errors there; the AtomicFile remembers them.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>
#include <ImfTestFile.h>

#include <Iex.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"

namespace vsl {
namespace {

// Library messages may span lines; ours are one line.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

class AtomicOStream : public Imf::OStream {
 public:
  explicit AtomicOStream(AtomicFile& f) : Imf::OStream(f.path().c_str()), f_(f) {}
  void write(const char c[], int n) override {
    if (!f_.write(c, std::size_t(n))) throw Iex::IoExc(f_.error_text());
  }
  std::uint64_t tellp() override { return f_.tell(); }
  void seekp(std::uint64_t pos) override {
    if (!f_.seek(pos)) throw Iex::IoExc(f_.error_text());
  }

 private:
  AtomicFile& f_;
};

const char* const kChannels[] = {"R", "G", "B", "A"};

}  // namespace

void write_exr(const std::string& path, const Image& img, const Metadata& meta, bool keep_alpha,
               const ImageWindow& window) {
  if (!img.valid())
    vsl::fail(path, ": cannot write: ", img.width, "x", img.height, " image holds ",
              img.rgba.size(), " floats");
  const bool part = window.full_width > 0 && window.full_height > 0;
  if (part && (window.x < 0 || window.y < 0 || window.x + img.width > window.full_width ||
               window.y + img.height > window.full_height))
    vsl::fail(path, ": cannot write: a ", img.width, "x", img.height, " window at ", window.x, ",", window.y,
              " does not fit in ", window.full_width, "x", window.full_height);
  try {
    const Imath::Box2i display(Imath::V2i(0, 0), part ? Imath::V2i(window.full_width - 1, window.full_height - 1)
                                                      : Imath::V2i(img.width - 1, img.height - 1));
    const Imath::Box2i data(Imath::V2i(window.x, window.y),
                            Imath::V2i(window.x + img.width - 1, window.y + img.height - 1));
    Imf::Header header(display, part ? data : display);
    header.compression() = Imf::ZIP_COMPRESSION;
    const int channels = keep_alpha ? 4 : 3;
    for (int c = 0; c < channels; ++c) header.channels().insert(kChannels[c], Imf::Channel(Imf::FLOAT));
    for (const auto& [key, value] : meta) header.insert(key, Imf::StringAttribute(value));

    Imf::FrameBuffer fb;
    const std::size_t xs = 4 * sizeof(float), ys = xs * std::size_t(img.width);
    // Slice takes char* even for output; OutputFile only reads through it.
    char* base = reinterpret_cast<char*>(const_cast<float*>(img.rgba.data()));
    const Imath::Box2i dw = header.dataWindow();
    for (int c = 0; c < channels; ++c)
      fb.insert(kChannels[c], Imf::Slice::Make(Imf::FLOAT, base + c * sizeof(float), dw, xs, ys));

    AtomicFile file(path);
    {
      AtomicOStream os(file);
      Imf::OutputFile out(os, header);
      out.setFrameBuffer(fb);
      out.writePixels(img.height);
    }  // the destructor writes the line offsets: commit only after it
    file.commit();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    vsl::fail(path, ": cannot write: ", one_line(e.what()));
  }
}

Image read_exr(const std::string& path, Metadata* meta, ImageWindow* window) {
  // Probe first: OpenEXR's messages for these cases are long and generic.
  if (std::error_code ec; std::filesystem::is_directory(path, ec)) {
    vsl::fail(path, ": cannot open: is a directory");
  } else if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    vsl::fail(path, ": cannot open: ", std::error_code(errno, std::generic_category()).message());
  }
  if (!Imf::isOpenExrFile(path.c_str())) vsl::fail(path, ": not an OpenEXR file");

  try {
    Imf::InputFile in(path.c_str());
    const Imf::Header& header = in.header();
    const Imath::Box2i dw = header.dataWindow();
    const std::int64_t w = std::int64_t(dw.max.x) - dw.min.x + 1;
    const std::int64_t h = std::int64_t(dw.max.y) - dw.min.y + 1;
    if (w <= 0 || h <= 0 || w > 65536 || h > 65536 || w * h > (std::int64_t(1) << 28))
      vsl::fail(path, ": unsupported data window ", w, "x", h);

    std::string missing;
    for (int c = 0; c < 3; ++c)
      if (!header.channels().findChannel(kChannels[c])) missing += kChannels[c];
    if (!missing.empty()) vsl::fail(path, ": no ", missing, " channel (need R, G, B)");
    for (int c = 0; c < 4; ++c) {
      const Imf::Channel* ch = header.channels().findChannel(kChannels[c]);
      if (ch && (ch->xSampling != 1 || ch->ySampling != 1))
        vsl::fail(path, ": subsampled channel ", kChannels[c], " is not supported");
    }

    Image img(static_cast<int>(w), static_cast<int>(h));
    Imf::FrameBuffer fb;
    const std::size_t xs = 4 * sizeof(float), ys = xs * std::size_t(w);
    for (int c = 0; c < 4; ++c)  // OpenEXR converts half/uint; a missing A gets the fill 1
      fb.insert(kChannels[c], Imf::Slice::Make(Imf::FLOAT, img.rgba.data() + c, dw, xs, ys, 1, 1,
                                               c == 3 ? 1.0 : 0.0));
    in.setFrameBuffer(fb);
    in.readPixels(dw.min.y, dw.max.y);

    if (window) {
      const Imath::Box2i disp = header.displayWindow();
      window->x = dw.min.x - disp.min.x, window->y = dw.min.y - disp.min.y;
      window->full_width = disp.max.x - disp.min.x + 1, window->full_height = disp.max.y - disp.min.y + 1;
    }
    if (meta) {
      meta->clear();
      for (auto it = header.begin(); it != header.end(); ++it)
        if (const auto* s = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
          meta->emplace_back(it.name(), s->value());
    }
    return img;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    vsl::fail(path, ": cannot read: ", one_line(e.what()));
  }
}

}  // namespace vsl
