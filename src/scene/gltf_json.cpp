// Checks on the raw JSON, run before tinygltf parses it. tinygltf casts every
// integer to int without a range check, reads an image's bufferView bytes
// without checking the view lies in its buffer, silently drops primitives it
// cannot parse, recurses over nested extras, and forgets buffer byteLengths.
#include <cctype>
#include <cstring>
#include <filesystem>
#include <limits>

#include "scene/gltf_json_util.h"

namespace vsl::gltf {
namespace {

constexpr std::size_t kMaxDepth = 64;  // tinygltf's extras parser recurses

// A step in a JSON path: an object key or an array index.
struct Step {
  std::string key;
  long long index = -1;
};
using Path = std::vector<Step>;

const char* singular(const std::string& plural) {
  static const std::pair<const char*, const char*> kNames[] = {
      {"accessors", "accessor"}, {"bufferViews", "bufferView"}, {"buffers", "buffer"},
      {"materials", "material"}, {"meshes", "mesh"},             {"nodes", "node"},
      {"scenes", "scene"},       {"cameras", "camera"},         {"images", "image"},
      {"textures", "texture"},   {"samplers", "sampler"},       {"skins", "skin"},
      {"animations", "animation"}};
  for (const auto& [p, s] : kNames)
    if (plural == p) return s;
  return nullptr;
}

std::string render(const Path& p, std::size_t from) {
  std::string s;
  for (std::size_t i = from; i < p.size(); ++i) {
    if (s.size() > 60) return s + "...";
    if (p[i].index >= 0) {
      s += cat('[', p[i].index, ']');
    } else {
      if (!s.empty()) s += '.';
      s += p[i].key;
    }
  }
  return s;
}

// "node 1" and the rest of the path ("translation[0]"), as messages name them.
std::pair<std::string, std::string> describe(const Path& p) {
  auto is_key = [&](std::size_t i, const char* k) { return i < p.size() && p[i].index < 0 && p[i].key == k; };
  auto is_index = [&](std::size_t i) { return i < p.size() && p[i].index >= 0; };
  if (is_key(0, "meshes") && is_index(1) && is_key(2, "primitives") && is_index(3))
    return {prim_name(p[1].index, p[3].index), render(p, 4)};
  if (is_key(0, "extensions") && is_key(1, "KHR_lights_punctual") && is_key(2, "lights") && is_index(3))
    return {name("light", p[3].index), render(p, 4)};
  if (!p.empty() && p[0].index < 0 && is_index(1))
    if (const char* s = singular(p[0].key)) return {name(s, p[1].index), render(p, 2)};
  return {"JSON", render(p, 0)};
}

// Strips nlohmann's "[json.exception.parse_error.101] " prefix.
std::string json_message(const char* what) {
  std::string s = what;
  if (s.rfind("[json.exception.", 0) == 0) {
    const std::size_t e = s.find("] ");
    if (e != std::string::npos) s = s.substr(e + 2);
  }
  return s;
}

// Parses while tracking the path, so that a number overflow ("1e999", which
// would otherwise become inf) can name its object, and limiting depth.
json parse(const Ctx& ctx, const char* text, std::size_t size) {
  struct Frame {
    bool array;
    long long index;
    std::string key;
  };
  struct TooDeep {};
  std::vector<Frame> stack;
  auto bump = [&] {
    if (!stack.empty() && stack.back().array) ++stack.back().index;
  };
  auto cb = [&](int, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        bump();
        stack.push_back({ev == json::parse_event_t::array_start, -1, {}});
        if (stack.size() > kMaxDepth) throw TooDeep{};
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key:
        if (!stack.empty() && parsed.is_string()) stack.back().key = parsed.get<std::string>();
        break;
      case json::parse_event_t::value:
        bump();
        break;
    }
    return true;
  };
  auto where = [&] {
    Path p;
    for (std::size_t i = 0; i < stack.size(); ++i) {
      const Frame& f = stack[i];
      const bool innermost = i + 1 == stack.size();
      if (f.array) p.push_back({{}, innermost ? f.index + 1 : f.index});
      else p.push_back({f.key, -1});
    }
    return describe(p);
  };
  try {
    return json::parse(text, text + size, cb);
  } catch (const TooDeep&) {
    const auto [object, rest] = where();
    ctx.fail(object, "JSON nested deeper than ", kMaxDepth, " levels at '", rest, "'");
  } catch (const json::out_of_range& e) {
    const auto [object, rest] = where();
    ctx.fail(object, "number out of range at '", rest, "' (", json_message(e.what()), ")");
  } catch (const json::exception& e) {
    ctx.fail("JSON", json_message(e.what()));
  }
}

bool is_size_key(const std::string& k) {
  return k == "byteOffset" || k == "byteLength" || k == "count" || k == "byteStride";
}

// tinygltf reads sizes as size_t and everything else as int (truncating).
void check_integers(const Ctx& ctx, const json& j, Path* path) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "extras" || it.key() == "min" || it.key() == "max") continue;
      path->push_back({it.key(), -1});
      check_integers(ctx, it.value(), path);
      path->pop_back();
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      path->push_back({{}, static_cast<long long>(i)});
      check_integers(ctx, j[i], path);
      path->pop_back();
    }
  } else if (j.is_number_integer()) {
    const bool size_key = !path->empty() && path->back().index < 0 && is_size_key(path->back().key);
    const auto [object, rest] = describe(*path);
    if (j.is_number_unsigned()) {
      if (!size_key && j.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<int>::max()))
        ctx.fail(object, "integer ", j.get<std::uint64_t>(), " out of range at '", rest, "'");
    } else {
      const std::int64_t v = j.get<std::int64_t>();
      if (size_key) ctx.fail(object, "'", rest, "' is negative (", v, ")");
      if (v < std::numeric_limits<int>::min())
        ctx.fail(object, "integer ", v, " out of range at '", rest, "'");
    }
  }
}

// tinygltf percent-decodes URIs before opening them.
std::string url_decode(const std::string& s) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) >= 0 && hex(s[i + 2]) >= 0) {
      out += char(hex(s[i + 1]) * 16 + hex(s[i + 2]));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// The data-URI prefixes tinygltf decodes; any other "data:" URI it would try
// to open as a file.
const char* data_uri_prefix(const std::string& uri) {
  static const char* kPrefixes[] = {
      "data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,",
      "data:image/jpeg;base64,", "data:image/png;base64,", "data:image/bmp;base64,",
      "data:image/gif;base64,", "data:text/plain;base64,"};
  for (const char* p : kPrefixes)
    if (uri.rfind(p, 0) == 0) return p;
  return nullptr;
}

// Bytes tinygltf's base64 decoder yields: it stops at the first non-base64 character.
std::uint64_t base64_size(const std::string& s, std::size_t from) {
  std::uint64_t n = 0;
  for (std::size_t i = from; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (!(std::isalnum(c) || c == '+' || c == '/')) break;
    ++n;
  }
  return n / 4 * 3 + (n % 4 > 1 ? n % 4 - 1 : 0);
}

void check_buffers(const Ctx& ctx, const json& root, bool glb, std::uint64_t glb_bin_size,
                   const std::string& base_dir, JsonFacts* facts) {
  const json* buffers = member(root, "buffers");
  if (!buffers) return;
  if (!buffers->is_array()) ctx.fail("buffers", "is not an array");
  std::uint64_t placeholder_bytes = 0;
  for (std::size_t i = 0; i < buffers->size(); ++i) {
    const json& b = (*buffers)[i];
    const std::string obj = name("buffer", i);
    if (!b.is_object()) ctx.fail(obj, "is not an object");
    const json* len = member(b, "byteLength");
    if (!len || !len->is_number_unsigned()) ctx.fail(obj, "byteLength is missing or not an integer");
    const std::uint64_t length = len->get<std::uint64_t>();
    if (length < 1) ctx.fail(obj, "byteLength must be at least 1");
    facts->buffer_lengths.push_back(length);

    const json* uri_value = member(b, "uri");
    if (uri_value && !uri_value->is_string()) ctx.fail(obj, "uri is not a string");
    const std::string uri = uri_value ? uri_value->get<std::string>() : std::string();
    facts->placeholder.push_back(0);
    if (uri.empty() && !(glb && i == 0) && declares(root, "EXT_meshopt_compression")) {
      // Bytes that only decompression provides; check_compression makes sure.
      facts->placeholder.back() = 1;
      placeholder_bytes += length;
      if (placeholder_bytes > kMaxDecodedBytes)
        ctx.fail(obj, "fallback buffers of more than ", kMaxDecodedBytes, " bytes in all");
    } else if (uri.empty()) {
      if (!glb) ctx.fail(obj, "has no uri (only a GLB's buffer 0 may omit it)");
      if (i != 0) ctx.fail(obj, "has no uri (only buffer 0 may use the GLB BIN chunk)");
      if (length > glb_bin_size)
        ctx.fail(obj, "byteLength ", length, " exceeds the GLB BIN chunk (", glb_bin_size, " bytes)");
    } else if (uri.rfind("data:", 0) == 0) {
      const char* prefix = data_uri_prefix(uri);
      if (!prefix) ctx.fail(obj, "unsupported data URI (expected base64 application/octet-stream)");
      const std::uint64_t n = base64_size(uri, std::strlen(prefix));
      if (n != length) ctx.fail(obj, "data URI holds ", n, " bytes, byteLength is ", length);
    } else {
      const std::filesystem::path file = std::filesystem::path(base_dir) / url_decode(uri);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec))
        ctx.fail(obj, "external file '", uri, "' not found");
      const std::uintmax_t n = std::filesystem::file_size(file, ec);
      if (ec) ctx.fail(obj, "cannot read external file '", uri, "'");
      if (n != length) ctx.fail(obj, "external file '", uri, "' is ", n, " bytes, byteLength is ", length);
    }
  }
}

// tinygltf decodes images stored in bufferViews straight from the buffer.
void check_images(const Ctx& ctx, const json& root, const JsonFacts& facts) {
  const json* images = member(root, "images");
  const json* views = member(root, "bufferViews");
  if (!images || !images->is_array()) return;
  for (std::size_t i = 0; i < images->size(); ++i) {
    const json* bv = member((*images)[i], "bufferView");
    if (!bv) continue;
    const std::string obj = name("image", i);
    if (!bv->is_number_unsigned() || !views || !views->is_array() ||
        bv->get<std::uint64_t>() >= views->size())
      ctx.fail(obj, "bufferView is out of range");
    const std::uint64_t v = bv->get<std::uint64_t>();
    const json& view = (*views)[v];
    const json* buffer = member(view, "buffer");
    if (!buffer || !buffer->is_number_unsigned() ||
        buffer->get<std::uint64_t>() >= facts.buffer_lengths.size())
      ctx.fail(name("bufferView", v), "buffer is missing or out of range");
    const std::uint64_t b = buffer->get<std::uint64_t>();
    if (facts.placeholder[b])  // tinygltf decodes images before anything is decompressed
      ctx.fail(obj, "bufferView ", v, " lies in buffer ", b,
               ", a fallback buffer without bytes of its own (compressed images are not supported)");
    const std::uint64_t offset = unsigned_or(view, "byteOffset", 0);
    const std::uint64_t length = unsigned_or(view, "byteLength", 0);
    std::uint64_t end = 0;
    if (length == 0 || !add_ok(offset, length, &end) || end > facts.buffer_lengths[b])
      ctx.fail(obj, "bufferView ", v, " range [", offset, ", ", offset + length, ") exceeds buffer ",
               b, " (length ", facts.buffer_lengths[b], ")");
  }
}

// tinygltf drops a primitive it cannot parse, which would shift the indices.
void check_primitives(const Ctx& ctx, const json& root) {
  const json* meshes = member(root, "meshes");
  if (!meshes || !meshes->is_array()) return;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json* prims = member((*meshes)[m], "primitives");
    if (!prims || !prims->is_array()) continue;
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const json* attrs = member((*prims)[p], "attributes");
      if (!attrs || !attrs->is_object()) ctx.fail(prim_name(m, p), "attributes missing or not an object");
      for (auto it = attrs->begin(); it != attrs->end(); ++it)
        if (!it->is_number_integer())
          ctx.fail(prim_name(m, p), "attribute ", it.key(), " is not an accessor index");
    }
  }
}

void check_extensions(const Ctx& ctx, const json& root) {
  const json* req = member(root, "extensionsRequired");
  if (!req) return;
  if (!req->is_array()) ctx.fail("extensionsRequired", "is not an array");
  for (const json& e : *req) {
    if (!e.is_string()) ctx.fail("extensionsRequired", "holds a non-string");
    const std::string ext = e.get<std::string>();
    bool known = false;
    for (const char* s : kSupportedExtensions) known = known || ext == s;
    if (!known) {
      std::string list;
      for (const char* s : kSupportedExtensions) list += (list.empty() ? "" : ", ") + std::string(s);
      ctx.fail("extensionsRequired", "extension '", ext, "' is not supported (supported: ", list, ")");
    }
  }
}

}  // namespace

void check_json(const Ctx& ctx, const char* text, std::size_t size, bool glb,
                std::uint64_t glb_bin_size, const std::string& base_dir, JsonFacts* facts,
                std::string* for_tinygltf) {
  const json root = parse(ctx, text, size);
  if (!root.is_object()) ctx.fail("JSON", "the root is not an object");
  const json* asset = member(root, "asset");
  const json* version = asset ? member(*asset, "version") : nullptr;
  if (!version || !version->is_string()) ctx.fail("asset", "missing asset.version");
  if (version->get<std::string>().rfind("2.", 0) != 0)
    ctx.fail("asset", "glTF version ", version->get<std::string>(), " (expected 2.x)");
  check_extensions(ctx, root);
  Path path;
  check_integers(ctx, root, &path);
  check_buffers(ctx, root, glb, glb_bin_size, base_dir, facts);
  check_images(ctx, root, *facts);
  check_primitives(ctx, root);
  check_compression(ctx, root, facts);
  facts->quantized = declares(root, "KHR_mesh_quantization");

  for_tinygltf->clear();
  bool rewrite = false;
  for (char p : facts->placeholder) rewrite = rewrite || p;
  for (const DracoPrimitive& d : facts->draco) rewrite = rewrite || d.indices >= 0;
  if (rewrite) {
    json copy = root;
    for (std::size_t i = 0; i < facts->placeholder.size(); ++i)
      if (facts->placeholder[i]) {
        copy["buffers"][i]["uri"] = "data:application/octet-stream;base64,AA==";
        copy["buffers"][i]["byteLength"] = 1;
      }
    for (const DracoPrimitive& d : facts->draco) copy["meshes"][d.mesh]["primitives"][d.prim].erase("indices");
    *for_tinygltf = copy.dump();
  }
}

}  // namespace vsl::gltf
