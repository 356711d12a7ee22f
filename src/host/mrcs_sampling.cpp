// MRCS sampling phase: seed weights, seeds drawn without replacement, and
// each column's nearest seed.
#include "host/mrcs_internal.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/random.h"

namespace vsl::mrcs_detail {


// a_j = |rho_j| sum_k |rho_k| - rho_j . sum_k rho_k for every column (two
// more passes: the row sums, then the dot products); values below 1e-12 of
// |rho_j| sum_k |rho_k| (parallel to the sum up to rounding) become 0.
std::vector<double> seed_weights(const ReducedMatrix& m, const Columns& c) {
  const std::size_t R = m.rows, N = m.cols;
  std::vector<glm::dvec3> sum(R, glm::dvec3(0.0));
  tbb::parallel_for(std::size_t(0), R, [&](std::size_t i) {
    glm::dvec3 s(0.0);
    const glm::vec3* row = m.rgb.data() + i * N;
    for (std::size_t j = 0; j < N; ++j) s += glm::dvec3(row[j]);
    sum[i] = s;
  });
  double total = 0.0;
  for (double x : c.norm) total += x;
  std::vector<double> a(N, 0.0);
  parallel_blocks(N, kColumnBlock, [&](std::size_t j0, std::size_t j1) {
    double dot[kColumnBlock] = {};
    for (std::size_t i = 0; i < R; ++i) {
      const glm::vec3* row = m.rgb.data() + i * N;
      for (std::size_t j = j0; j < j1; ++j) dot[j - j0] += glm::dot(glm::dvec3(row[j]), sum[i]);
    }
    for (std::size_t j = j0; j < j1; ++j) {
      const double full = c.norm[j] * total, v = full - dot[j - j0];
      a[j] = v > 1e-12 * full ? v : 0.0;
    }
  });
  return a;
}


// Seeds of the sampling phase: up to `count` distinct columns of `cand`,
// drawn without replacement with probability proportional to a_j
// (Efraimidis-Spirakis keys log(u) / a_j, largest first); columns with
// a_j == 0 come after all columns with a_j > 0, among themselves proportional
// to |rho_j|. A column whose (sketched) direction is bitwise that of an
// earlier seed is skipped: it would only make a second cluster of the same
// direction. Returned sorted by column index.
std::vector<std::uint32_t> pick_seeds(const std::vector<std::uint32_t>& cand,
                                      const std::vector<double>& a, const Columns& c,
                                      std::size_t count, Pcg32& rng) {
  struct Key {
    int tier;
    double key;
    std::uint32_t j;
  };
  std::vector<Key> keys(cand.size());
  for (std::size_t t = 0; t < cand.size(); ++t) {
    const std::uint32_t j = cand[t];
    const double lu = std::log(uniform53(rng));
    keys[t] = a[j] > 0.0 ? Key{1, lu / a[j], j} : Key{0, lu / c.norm[j], j};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    if (x.tier != y.tier) return x.tier > y.tier;
    if (x.key != y.key) return x.key > y.key;
    return x.j < y.j;
  });
  const std::size_t bytes = c.dims * sizeof(float);
  auto hash = [&](std::uint32_t j) {
    const float* d = c.d(j);
    std::uint64_t h = 1469598103934665603ull;
    for (std::size_t k = 0; k < c.dims; ++k) {
      std::uint32_t bits;
      std::memcpy(&bits, d + k, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
    return h;
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> seen;
  std::vector<std::uint32_t> seeds;
  for (std::size_t t = 0; t < keys.size() && seeds.size() < count; ++t) {
    const std::uint32_t j = keys[t].j;
    std::vector<std::uint32_t>& same_hash = seen[hash(j)];
    bool dup = false;
    for (std::uint32_t s : same_hash) dup = dup || std::memcmp(c.d(s), c.d(j), bytes) == 0;
    if (dup) continue;
    same_hash.push_back(j);
    seeds.push_back(j);
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

// The nearest seed of G columns y[0..G): acc = y . seed over all seed tiles,
// score = mass_s * (1 - acc). Compiled twice (AVX2 + FMA and baseline) and
// picked at run time. G x kTile accumulators fit the 16 vector registers.
constexpr std::size_t G = 6;
__attribute__((target_clones("arch=x86-64-v3", "default"))) void nearest_of_group(
    const float* const* y, std::size_t dims, const float* T, std::size_t tiles, const float* ws,
    std::size_t S, std::uint32_t* out) {
  float best_score[G];
  std::fill(best_score, best_score + G, std::numeric_limits<float>::infinity());
  std::fill(out, out + G, 0u);
  for (std::size_t tile = 0; tile < tiles; ++tile) {
    float acc[G][kTile] = {};
    const float* t = T + tile * dims * kTile;
    for (std::size_t k = 0; k < dims; ++k, t += kTile)
      for (std::size_t q = 0; q < G; ++q) {
        const float yk = y[q][k];
        for (std::size_t l = 0; l < kTile; ++l) acc[q][l] += yk * t[l];
      }
    for (std::size_t q = 0; q < G; ++q)
      for (std::size_t l = 0; l < kTile && tile * kTile + l < S; ++l) {
        const float score = ws[tile * kTile + l] * std::max(0.0f, 1.0f - acc[q][l]);
        if (score < best_score[q]) {
          best_score[q] = score;
          out[q] = std::uint32_t(tile * kTile + l);
        }
      }
  }
}

// For every column of `cols`, the index of the seed s minimising
// mass_s (1 - cos(rho_j, rho_s)) (ties: the lower seed index), with the
// cosine taken between the unit sketched directions; the seed directions are
// stored tile by tile (kTile seeds, all dims).
std::vector<std::uint32_t> nearest_seed(const Columns& c, const std::vector<std::uint32_t>& cols,
                                        const std::vector<std::uint32_t>& seeds,
                                        const std::vector<double>& mass) {
  const std::size_t S = seeds.size(), tiles = (S + kTile - 1) / kTile, dims = c.dims;
  std::vector<float> T(tiles * dims * kTile, 0.0f);  // T[(tile * dims + k) * kTile + l]
  std::vector<float> ws(tiles * kTile, std::numeric_limits<float>::infinity());
  for (std::size_t s = 0; s < S; ++s) {
    const float* d = c.d(seeds[s]);
    for (std::size_t k = 0; k < dims; ++k) T[((s / kTile) * dims + k) * kTile + s % kTile] = d[k];
    ws[s] = float(mass[s]);
  }
  std::vector<std::uint32_t> best(cols.size(), 0);
  parallel_blocks(cols.size(), 16 * G, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t g = b0; g < b1; g += G) {
      const float* y[G];
      std::uint32_t out[G];
      for (std::size_t q = 0; q < G; ++q) y[q] = c.d(cols[std::min(g + q, b1 - 1)]);
      nearest_of_group(y, dims, T.data(), tiles, ws.data(), S, out);
      for (std::size_t q = 0; q < G && g + q < b1; ++q) best[g + q] = out[q];
    }
  });
  return best;
}


}  // namespace vsl::mrcs_detail
