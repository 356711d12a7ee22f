// Reading a .gltf/.glb file: the container checks tinygltf skips, then
// tinygltf itself behind file-system callbacks that cannot surprise us.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>

#include "scene/gltf_internal.h"

namespace vsl::gltf {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

void put32(std::vector<unsigned char>* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}

// Reads a whole file, refusing sizes tinygltf cannot index with int.
bool read_bytes(const std::string& path, std::vector<unsigned char>* out, std::string* why) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    *why = "file not found";
    return false;
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    *why = "not a regular file";
    return false;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) {
    *why = cat("cannot read size (", ec.message(), ")");
    return false;
  }
  if (size > kMaxFileBytes) {
    *why = cat("file too large (", size, " bytes)");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open file";
    return false;
  }
  out->resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    *why = "read error";
    return false;
  }
  return true;
}

// tinygltf's file-system hooks: no path expansion, no writing, bounded reads.
bool fs_exists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}
std::string fs_expand(const std::string& path, void*) { return path; }
bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::string why;
  if (read_bytes(path, out, &why)) return true;
  if (err) *err += why;
  return false;
}
bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is disabled";
  return false;
}

// Width and height from a PNG or JPEG header (glTF's two core image formats).
bool image_size(const unsigned char* p, std::size_t n, std::uint64_t* w, std::uint64_t* h) {
  auto be16 = [&](std::size_t i) { return std::uint64_t(p[i]) << 8 | p[i + 1]; };
  auto be32 = [&](std::size_t i) { return be16(i) << 16 | be16(i + 2); };
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (n >= 24 && std::memcmp(p, kPng, 8) == 0) {
    *w = be32(16);
    *h = be32(20);
    return true;
  }
  if (n < 4 || p[0] != 0xFF || p[1] != 0xD8) return false;
  for (std::size_t i = 2; i + 9 < n;) {  // walk the JPEG segments to the frame header
    if (p[i] != 0xFF) return false;
    const unsigned char marker = p[i + 1];
    if (marker == 0xFF) {
      ++i;
      continue;
    }
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      *h = be16(i + 5);
      *w = be16(i + 7);
      return true;
    }
    i += 2 + be16(i + 2);
  }
  return false;
}

// tinygltf's image hook: refuse what is not PNG/JPEG or would decode to an
// absurd size (stb_image allocates from the header), then decode as usual.
bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int w,
                int h, const unsigned char* bytes, int size, void* user) {
  const Ctx& ctx = *static_cast<const Ctx*>(user);
  std::uint64_t width = 0, height = 0;
  if (size <= 0 || !image_size(bytes, std::size_t(size), &width, &height))
    ctx.fail(name("image", index), "is not a PNG or JPEG image");
  if (width == 0 || height == 0 || width * height > kMaxImagePixels)
    ctx.fail(name("image", index), width, "x", height, " pixels exceed the limit of ", kMaxImagePixels);
  return tinygltf::LoadImageData(image, index, err, warn, w, h, bytes, size, nullptr);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// The JSON and BIN chunks of a GLB, after checking the container.
struct Glb {
  const unsigned char* json = nullptr;
  std::size_t json_size = 0;
  const unsigned char* bin = nullptr;
  std::size_t bin_size = 0;
  bool has_bin = false;
  bool json_has_nul = false;  // NUL padding: tinygltf's JSON parser rejects it
};

Glb parse_glb(const Ctx& ctx, const std::vector<unsigned char>& d) {
  const std::uint64_t size = d.size();
  if (size < 12) ctx.fail("GLB", "truncated header (", size, " bytes)");
  if (le32(&d[0]) != kGlbMagic) ctx.fail("GLB", "bad magic (expected 'glTF')");
  if (le32(&d[4]) != 2) ctx.fail("GLB", "version ", le32(&d[4]), " (expected 2)");
  if (le32(&d[8]) != size)
    ctx.fail("GLB", "header length ", le32(&d[8]), " does not match the file size ", size,
             " (truncated?)");
  Glb g;
  std::uint64_t at = 12;
  for (int chunk = 0; at < size; ++chunk) {
    if (size - at < 8) ctx.fail("GLB", "chunk ", chunk, ": truncated chunk header");
    const std::uint64_t len = le32(&d[at]);
    const std::uint32_t type = le32(&d[at + 4]);
    if (len > size - at - 8)
      ctx.fail("GLB", "chunk ", chunk, ": length ", len, " at offset ", at,
               " exceeds the file (", size, " bytes)");
    const unsigned char* body = d.data() + at + 8;
    if (chunk == 0) {
      if (type != kChunkJson) ctx.fail("GLB", "chunk 0 is not JSON");
      g.json = body;
      g.json_size = len;
    } else if (chunk == 1) {
      if (type != kChunkBin) ctx.fail("GLB", "chunk 1 is not BIN");
      g.bin = body;
      g.bin_size = len;
      g.has_bin = true;
    }  // later chunks: unknown types are to be ignored (glTF 2.0, GLB layout)
    at += 8 + len;
  }
  if (!g.json) ctx.fail("GLB", "no JSON chunk");
  // Exporters pad JSON with spaces, some with NULs.
  while (g.json_size > 0 && (g.json[g.json_size - 1] == 0 || g.json[g.json_size - 1] == ' ')) {
    if (g.json[g.json_size - 1] == 0) g.json_has_nul = true;
    --g.json_size;
  }
  return g;
}

// Rebuilds a GLB the way tinygltf insists on (4-aligned chunks, a BIN chunk of
// at least 4 bytes or none), so that it accepts what the spec allows.
std::vector<unsigned char> canonical_glb(const Glb& g) {
  std::vector<unsigned char> out;
  const std::size_t json_len = (g.json_size + 3) & ~std::size_t(3);
  const std::size_t bin_len = g.bin_size == 0 ? 0 : std::max<std::size_t>(4, (g.bin_size + 3) & ~std::size_t(3));
  const std::size_t total = 12 + 8 + json_len + (bin_len ? 8 + bin_len : 0);
  out.reserve(total);
  put32(&out, kGlbMagic);
  put32(&out, 2);
  put32(&out, std::uint32_t(total));
  put32(&out, std::uint32_t(json_len));
  put32(&out, kChunkJson);
  out.insert(out.end(), g.json, g.json + g.json_size);
  out.resize(out.size() + (json_len - g.json_size), ' ');
  if (bin_len) {
    put32(&out, std::uint32_t(bin_len));
    put32(&out, kChunkBin);
    out.insert(out.end(), g.bin, g.bin + g.bin_size);
    out.resize(out.size() + (bin_len - g.bin_size), 0);
  }
  return out;
}

std::string first_line(const std::string& s) {
  std::size_t b = 0;
  while (b < s.size() && (s[b] == '\n' || s[b] == '\r' || s[b] == ' ')) ++b;
  const std::size_t e = s.find_first_of("\r\n", b);
  return s.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

}  // namespace

std::string one_line(const std::string& s) {
  constexpr std::size_t kMax = 400;
  std::string out;
  out.reserve(std::min(s.size(), kMax + 3));
  for (char ch : s) {
    if (out.size() >= kMax) {
      out += "...";
      break;
    }
    const unsigned char u = static_cast<unsigned char>(ch);
    out += (u < 0x20 || u == 0x7f) ? '?' : ch;
  }
  return out;
}

void read_model(const Ctx& ctx, tinygltf::Model* model, JsonFacts* facts) {
  const std::string ext = lower_extension(ctx.path);
  std::vector<unsigned char> data;
  std::string why;
  if (!read_bytes(ctx.path, &data, &why)) ctx.fail("file", why);
  if (ext != ".gltf" && ext != ".glb") ctx.fail("file", "not a glTF file (expected .gltf or .glb)");
  if (data.empty()) ctx.fail("file", "empty file");

  // The content decides the container; the extension only has to be a glTF one.
  const bool glb = data.size() >= 4 && le32(data.data()) == kGlbMagic;
  std::size_t first = 0;
  if (!glb) {
    if (data.size() >= 3 && data[0] == 0xEF && data[1] == 0xBB && data[2] == 0xBF) first = 3;
    while (first < data.size() && std::isspace(data[first])) ++first;
    if (first == data.size() || data[first] != '{') {
      if (ext == ".glb") ctx.fail("GLB", "bad magic (expected 'glTF')");
      ctx.fail("file", "not a glTF file (neither GLB magic nor a JSON object)");
    }
  }

  const std::string base_dir = std::filesystem::path(ctx.path).parent_path().string();
  std::vector<unsigned char> repacked;
  std::string rewritten;  // the JSON tinygltf is given instead, if any
  const unsigned char* bytes = data.data();
  std::size_t size = data.size();
  if (glb) {
    Glb g = parse_glb(ctx, data);
    check_json(ctx, reinterpret_cast<const char*>(g.json), g.json_size, true, g.bin_size,
               base_dir, facts, &rewritten);
    if (!rewritten.empty()) {
      g.json = reinterpret_cast<const unsigned char*>(rewritten.data());
      g.json_size = rewritten.size();
    }
    if (!rewritten.empty() || g.json_has_nul || (g.has_bin && (g.bin_size < 4 || g.bin_size % 4 != 0))) {
      repacked = canonical_glb(g);
      bytes = repacked.data();
      size = repacked.size();
    }
  } else {
    check_json(ctx, reinterpret_cast<const char*>(data.data()), data.size(), false, 0, base_dir,
               facts, &rewritten);
    if (!rewritten.empty()) {
      bytes = reinterpret_cast<const unsigned char*>(rewritten.data());
      size = rewritten.size();
    }
  }

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fs_exists, &fs_expand, &fs_read, &fs_write, nullptr});
  loader.SetImageLoader(&load_image, const_cast<Ctx*>(&ctx));
  std::string err, warn;  // warnings (e.g. unused external images) are not surfaced
  bool ok = false;
  try {
    ok = glb ? loader.LoadBinaryFromMemory(model, &err, &warn, bytes, unsigned(size), base_dir)
             : loader.LoadASCIIFromString(model, &err, &warn, reinterpret_cast<const char*>(bytes),
                                          unsigned(size), base_dir);
  } catch (const Error&) {
    throw;  // from our image hook, already naming the image
  } catch (const std::exception& e) {
    ctx.fail("tinygltf", e.what());
  }
  if (!ok) ctx.fail("tinygltf", err.empty() ? std::string("load failed") : first_line(err));

  if (model->buffers.size() != facts->buffer_lengths.size())
    ctx.fail("buffers", "tinygltf loaded ", model->buffers.size(), " buffers, the JSON declares ",
             facts->buffer_lengths.size());
  for (std::size_t i = 0; i < model->buffers.size(); ++i)
    if (facts->placeholder[i])  // decompression fills it
      model->buffers[i].data.assign(std::size_t(facts->buffer_lengths[i]), 0);
  for (std::size_t i = 0; i < model->buffers.size(); ++i)
    if (model->buffers[i].data.size() < facts->buffer_lengths[i])
      ctx.fail(name("buffer", i), "holds ", model->buffers[i].data.size(),
               " bytes, byteLength is ", facts->buffer_lengths[i]);
}

}  // namespace vsl::gltf
