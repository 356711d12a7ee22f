#include "core/image_merge.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "core/error.h"

namespace vsl {

namespace {

const std::string* find(const Metadata& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return &v;
  return nullptr;
}

int int_attribute(const ImagePart& p, const char* key) {
  const std::string* v = find(p.meta, key);
  if (!v) fail(p.path, ": no ", key, " attribute");
  try {
    std::size_t used = 0;
    const long n = std::stol(*v, &used);
    if (used == v->size() && n >= 0 && n <= (1L << 30)) return int(n);
  } catch (const std::exception&) {
  }
  fail(p.path, ": ", key, " '", *v, "' is not a count");
}

// The first word where two settings lines differ, for a one-line message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string wa, wb, name;
  while (true) {
    const bool ga = bool(ia >> wa), gb = bool(ib >> wb);
    if (!ga || !gb) return ga || gb ? "the number of settings" : "nothing";
    if (wa != wb) return cat(name, " ", wa, " against ", wb);
    name = wa;
  }
}

struct Range {
  int first, passes;
  const ImagePart* part;
};

std::string tile_name(const ImageWindow& w, const Image& img) {
  return cat("the tile ", w.x, "..", w.x + img.width, " x ", w.y, "..", w.y + img.height);
}

}  // namespace

ImagePart read_part(const std::string& path) {
  ImagePart p;
  p.path = path;
  p.image = read_exr(path, &p.meta, &p.window);
  return p;
}

MergedImage merge_parts(const std::vector<ImagePart>& parts) {
  if (parts.empty()) fail("merge: no parts given");
  const ImagePart& first = parts.front();
  const std::string* settings = find(first.meta, "vsl:settings");
  const std::string* scene = find(first.meta, "vsl:scene");
  if (!settings || !scene) fail(first.path, ": not a vsl render (no vsl:settings or vsl:scene attribute)");
  const bool progressive = find(first.meta, "vsl:passes") != nullptr;
  const int W = first.window.full_width, H = first.window.full_height;

  // Tiles by data window, each with its pass ranges.
  using Key = std::tuple<int, int, int, int>;
  std::map<Key, std::vector<Range>> tiles;
  for (const ImagePart& p : parts) {
    const std::string* s = find(p.meta, "vsl:settings");
    const std::string* sc = find(p.meta, "vsl:scene");
    if (!s || !sc) fail(p.path, ": not a vsl render (no vsl:settings or vsl:scene attribute)");
    if (*sc != *scene) fail(p.path, ": scene '", *sc, "' is not ", first.path, "'s '", *scene, "'");
    if (*s != *settings) fail(p.path, ": settings differ from ", first.path, "'s: ", first_difference(*s, *settings));
    if (p.window.full_width != W || p.window.full_height != H)
      fail(p.path, ": part of a ", p.window.full_width, "x", p.window.full_height, " image, not ", W, "x", H);
    if ((find(p.meta, "vsl:passes") != nullptr) != progressive)
      fail(p.path, ": ", progressive ? "has no" : "has a", " pass count, unlike ", first.path);
    Range r{0, 1, &p};
    if (progressive) r = {int_attribute(p, "vsl:passFirst"), int_attribute(p, "vsl:passes"), &p};
    if (r.passes < 1) fail(p.path, ": holds no pass");
    tiles[{p.window.x, p.window.y, p.image.width, p.image.height}].push_back(r);
  }

  // The tiles cover the image exactly once.
  std::vector<const ImagePart*> owner(std::size_t(W) * H, nullptr);
  for (const auto& [key, rs] : tiles) {
    const ImagePart& p = *rs.front().part;
    for (int y = p.window.y; y < p.window.y + p.image.height; ++y)
      for (int x = p.window.x; x < p.window.x + p.image.width; ++x) {
        const ImagePart*& o = owner[std::size_t(y) * W + x];
        if (o) fail(p.path, ": ", tile_name(p.window, p.image), " overlaps ", o->path, "'s at pixel ", x, ",", y);
        o = &p;
      }
  }
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (!owner[i])
      fail("merge: no part covers pixel ", i % std::size_t(W), ",", i / std::size_t(W), " of the ", W, "x", H,
           " image (a tile is missing)");

  // Each tile's ranges: disjoint, and the same for every tile.
  std::vector<std::pair<int, int>> ranges;
  for (auto& [key, rs] : tiles) {
    std::sort(rs.begin(), rs.end(), [](const Range& a, const Range& b) { return a.first < b.first; });
    for (std::size_t i = 1; i < rs.size(); ++i)
      if (rs[i].first < rs[i - 1].first + rs[i - 1].passes) {
        if (!progressive) fail(rs[i].part->path, " and ", rs[i - 1].part->path, " are the same tile");
        fail(rs[i].part->path, ": passes ", rs[i].first, ":", rs[i].first + rs[i].passes, " overlap ",
             rs[i - 1].part->path, "'s ", rs[i - 1].first, ":", rs[i - 1].first + rs[i - 1].passes);
      }
    std::vector<std::pair<int, int>> these;
    for (const Range& r : rs) these.emplace_back(r.first, r.passes);
    if (ranges.empty()) ranges = these;
    else if (these != ranges)
      fail(rs.front().part->path, ": ", tile_name(rs.front().part->window, rs.front().part->image),
           " has other pass ranges than ", tiles.begin()->second.front().part->path, "'s tile");
  }

  MergedImage out;
  out.image = Image(W, H);
  for (const auto& [key, rs] : tiles) {
    const ImageWindow& w = rs.front().part->window;
    const int tw = std::get<2>(key), th = std::get<3>(key);
    double total = 0.0;
    for (const Range& r : rs) total += r.passes;
    for (int y = 0; y < th; ++y)
      for (int x = 0; x < tw; ++x) {
        float* d = out.image.at(w.x + x, w.y + y);
        for (int c = 0; c < 3; ++c) {
          if (rs.size() == 1) {
            d[c] = rs.front().part->image.at(x, y)[c];  // exact: tiles join bit for bit
            continue;
          }
          double sum = 0.0;
          for (const Range& r : rs) sum += double(r.passes) * double(r.part->image.at(x, y)[c]);
          d[c] = float(sum / total);
        }
        d[3] = 1.0f;
      }
  }
  int passes = 0, pass_first = 1 << 30;
  for (const auto& [f, n] : ranges) passes += n, pass_first = std::min(pass_first, f);
  out.tiles = int(tiles.size());
  out.pass_ranges = int(ranges.size());
  for (const auto& [k, v] : first.meta)
    if (k == "vsl:scene" || k == "vsl:settings" || k == "vsl:spp" || k == "vsl:device" || k == "vsl:gitRevision")
      out.meta.emplace_back(k, v);
  if (progressive) {
    out.meta.emplace_back("vsl:passes", std::to_string(passes));
    out.meta.emplace_back("vsl:passFirst", std::to_string(pass_first));
  }
  return out;
}

}  // namespace vsl
