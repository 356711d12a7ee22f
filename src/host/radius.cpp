#include "host/radius.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <nanoflann.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "core/error.h"

namespace vsl {

namespace {

// nanoflann's dataset interface over distinct positions.
struct Cloud {
  const std::vector<glm::vec3>& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t d) const { return points[i][int(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud>,
                                                 Cloud, 3, std::uint32_t>;

bool less_xyz(const glm::vec3& a, const glm::vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// Interleaves the low 21 bits of x, y, z (x lowest).
std::uint64_t spread(std::uint32_t v) {
  std::uint64_t x = v & 0x1fffffu;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

std::uint64_t morton3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
  return spread(x) | spread(y) << 1 | spread(z) << 2;
}

float constant_radius(const std::vector<glm::vec3>& points, const Scene& scene, float fraction) {
  float R = scene.bounds.radius();
  if (!(R > 0.0f) || !std::isfinite(R)) {
    Bounds b;
    for (const glm::vec3& p : points) b.extend(p);
    R = b.radius();
  }
  if (!(R > 0.0f) || !std::isfinite(R)) R = 1.0f;
  const float r = fraction * R;
  return r > 0.0f && std::isfinite(r) ? r : R;
}

// The radius of every point among the others (the rules in radius.h).
std::vector<float> radii_of(const std::vector<glm::vec3>& pos, const Scene& scene, const RadiusOptions& options) {
  const float fallback = constant_radius(pos, scene, options.constant_fraction);
  if (options.constant || pos.size() < 2)  // a lone light has no neighbour
    return std::vector<float>(pos.size(), fallback);

  // Distinct positions with their multiplicities: coincident lights would
  // otherwise cost a query of the whole stack each. Sorted along a Morton
  // curve (ties by exact position), so that equal positions are adjacent and
  // consecutive queries touch nearby tree nodes.
  Bounds box;
  for (const glm::vec3& p : pos) box.extend(p);
  const glm::dvec3 lo(box.lo);
  const glm::dvec3 extent = glm::max(glm::dvec3(box.hi) - lo, glm::dvec3(1e-300));
  struct Key {
    std::uint64_t morton;
    std::uint32_t index;
  };
  std::vector<Key> keys(pos.size());
  tbb::parallel_for(std::size_t(0), pos.size(), [&](std::size_t i) {
    const glm::dvec3 q = glm::clamp((glm::dvec3(pos[i]) - lo) / extent, 0.0, 1.0) * 2097151.0;
    keys[i] = {morton3(std::uint32_t(q.x), std::uint32_t(q.y), std::uint32_t(q.z)), std::uint32_t(i)};
  });
  tbb::parallel_sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    if (a.morton != b.morton) return a.morton < b.morton;
    const glm::vec3& pa = pos[a.index];
    const glm::vec3& pb = pos[b.index];
    if (less_xyz(pa, pb)) return true;
    if (less_xyz(pb, pa)) return false;
    return a.index < b.index;
  });
  std::vector<glm::vec3> points;
  std::vector<std::uint32_t> multiplicity;
  std::vector<std::uint32_t> unique_of(pos.size());
  for (const Key& key : keys) {
    const std::uint32_t i = key.index;
    if (points.empty() || !(points.back() == pos[i])) {
      points.push_back(pos[i]);
      multiplicity.push_back(0);
    }
    ++multiplicity.back();
    unique_of[i] = std::uint32_t(points.size() - 1);
  }
  if (points.size() == 1) return std::vector<float>(pos.size(), fallback);

  const Cloud cloud{points};
  Tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const std::size_t want = std::min<std::size_t>(std::size_t(options.k) + 1, points.size());
  const std::uint64_t k = std::uint64_t(options.k);
  std::vector<float> radius_of(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
    std::vector<std::uint32_t> idx(want);
    std::vector<float> d2(want);
    for (std::size_t u = range.begin(); u != range.end(); ++u) {
      const std::size_t found = tree.knnSearch(&points[u].x, want, idx.data(), d2.data());
      // Walk outward: this point's own duplicates first (distance 0), then
      // the neighbours (skipping itself) with their multiplicities.
      std::uint64_t others = multiplicity[u] - 1;
      float r = 0.0f;
      float last = 0.0f;
      float first_positive = 0.0f;
      bool reached = others >= k;
      for (std::size_t j = 0; j < found && !reached; ++j) {
        if (idx[j] == u) continue;
        const float d = std::sqrt(d2[j]);
        last = d;
        if (first_positive == 0.0f && d > 0.0f) first_positive = d;
        others += multiplicity[idx[j]];
        if (others >= k) {
          r = d;
          reached = true;
        }
      }
      if (!reached) r = last;  // fewer than k others: the farthest
      if (!(r > 0.0f)) {
        // More than k lights here: the nearest light elsewhere.
        if (first_positive == 0.0f)
          for (std::size_t j = 0; j < found; ++j)
            if (idx[j] != u && d2[j] > 0.0f) {
              first_positive = std::sqrt(d2[j]);
              break;
            }
        r = first_positive;
      }
      r *= options.scale;
      radius_of[u] = r > 0.0f && std::isfinite(r) ? r : fallback;
    }
  });
  std::vector<float> out(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) out[i] = radius_of[unique_of[i]];
  return out;
}

RadiusStats stats_of(std::vector<float> r) {
  RadiusStats s;
  if (r.empty()) return s;
  s.min = *std::min_element(r.begin(), r.end());
  s.max = *std::max_element(r.begin(), r.end());
  const auto mid = r.begin() + std::ptrdiff_t(r.size() / 2);
  std::nth_element(r.begin(), mid, r.end());
  s.median = *mid;
  return s;
}

void check_options(const RadiusOptions& options) {
  if (options.k < 1) fail("radius: k = ", options.k, " must be at least 1");
  if (!(options.scale > 0.0f) || !std::isfinite(options.scale))
    fail("radius: scale ", options.scale, " must be positive");
}

glm::vec3 checked_position(const VirtualLight& l, std::size_t i) {
  if (!std::isfinite(l.p.x) || !std::isfinite(l.p.y) || !std::isfinite(l.p.z))
    fail("radius: light ", i, " has a non-finite position");
  return l.p;
}

}  // namespace

RadiusStats radius_stats(const std::vector<VirtualLight>& lights) {
  std::vector<float> r(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) r[i] = lights[i].radius;
  return stats_of(std::move(r));
}

RadiusStats assign_radii(std::vector<VirtualLight>& lights, const Scene& scene,
                         const RadiusOptions& options) {
  check_options(options);
  std::vector<glm::vec3> pos(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) pos[i] = checked_position(lights[i], i);
  const std::vector<float> r = radii_of(pos, scene, options);
  for (std::size_t i = 0; i < lights.size(); ++i) lights[i].radius = r[i];
  return stats_of(r);
}

RadiusStats assign_indirect_radii(std::vector<VirtualLight>& lights, const Scene& scene,
                                  const RadiusOptions& options) {
  check_options(options);
  std::vector<glm::vec3> pos;
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (lights[i].bounce > 0) pos.push_back(checked_position(lights[i], i));
  const std::vector<float> r = radii_of(pos, scene, options);
  std::size_t k = 0;
  for (VirtualLight& l : lights) l.radius = l.bounce > 0 ? r[k++] : 0.0f;
  return stats_of(r);
}

}  // namespace vsl
