// MRCS clustering (see mrcs.h for the algorithm and the choices made).
#include "host/mrcs.h"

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

namespace vsl {
namespace {

// Independent random streams of one seed, one per use.
constexpr std::uint64_t kStreamSketch = 0x51;
constexpr std::uint64_t kStreamSeeds = 0x52;
constexpr std::uint64_t kStreamSplit = 0x53;
constexpr std::uint64_t kStreamPick = 0x54;

constexpr std::size_t kColumnBlock = 256;  // columns per task of a column pass
constexpr std::size_t kTile = 8;           // seeds per register tile of the assignment
constexpr int kPowerIterations = 2;         // refining the line of a split

// Uniform in (0, 1) with 53 random bits.
double uniform53(Pcg32& rng) {
  const std::uint64_t hi = rng.next() >> 5, lo = rng.next() >> 6;  // 27 + 26 bits
  return (double((hi << 26) | lo) + 0.5) * 0x1p-53;
}

// Uniform integer in [0, n), n >= 1.
std::size_t below(Pcg32& rng, std::size_t n) {
  return std::min(n - 1, std::size_t(uniform53(rng) * double(n)));
}

// Calls f(begin, end) for consecutive blocks of [0, n), in parallel. The
// blocks depend on n and block only, so per-block results are deterministic.
template <class F>
void parallel_blocks(std::size_t n, std::size_t block, F&& f) {
  const std::size_t blocks = (n + block - 1) / block;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t b = r.begin(); b != r.end(); ++b)
                        f(b * block, std::min(n, (b + 1) * block));
                    });
}

// What the clustering knows about the columns: exact norms and the (sketched)
// unit directions.
struct Columns {
  std::size_t n = 0, dims = 0;
  std::vector<double> norm;      // |rho_j|
  std::vector<float> dir;        // dims floats per column: unit direction, zero if norm == 0
  std::vector<double> dir_norm;  // |dir_j| in double: 1 up to rounding, 0 if norm == 0
  const float* d(std::size_t j) const { return dir.data() + j * dims; }
};

// One pass over the matrix: norms and sketched directions. The sketch maps
// coordinate k of a column (row k / 3, channel k % 3) to bucket[k] with sign[k]:
// a balanced random assignment (a shuffled k % dims) with random signs, i.e.
// a count sketch; for 3R <= sketch_dims (or sketch_dims == 0) the identity.
Columns measure(const ReducedMatrix& m, const ClusterOptions& o) {
  const std::size_t R = m.rows, N = m.cols, D = 3 * R;
  const bool exact = o.sketch_dims == 0 || D <= o.sketch_dims;
  Columns c;
  c.n = N;
  c.dims = exact ? std::max<std::size_t>(D, 1) : o.sketch_dims;
  const std::size_t dims = c.dims;
  std::vector<std::uint32_t> bucket(D);
  std::vector<float> sign(D, 1.0f);
  for (std::size_t k = 0; k < D; ++k) bucket[k] = std::uint32_t(k % dims);
  if (!exact) {
    Pcg32 rng(o.seed, kStreamSketch);
    for (std::size_t k = D; k-- > 1;) std::swap(bucket[k], bucket[below(rng, k + 1)]);
    for (std::size_t k = 0; k < D; ++k) sign[k] = (rng.next() & 1u) ? 1.0f : -1.0f;
  }
  c.norm.assign(N, 0.0);
  c.dir.assign(N * dims, 0.0f);
  c.dir_norm.assign(N, 0.0);
  parallel_blocks(N, kColumnBlock, [&](std::size_t j0, std::size_t j1) {
    const std::size_t nb = j1 - j0;
    double n2[kColumnBlock] = {};
    float* y = c.dir.data() + j0 * dims;
    for (std::size_t i = 0; i < R; ++i) {
      const glm::vec3* row = m.rgb.data() + i * N + j0;
      for (std::size_t t = 0; t < nb; ++t) {
        const glm::dvec3 v(row[t]);
        n2[t] += glm::dot(v, v);
      }
      for (std::size_t ch = 0; ch < 3; ++ch) {
        const std::size_t k = bucket[3 * i + ch];
        const float s = sign[3 * i + ch];
        for (std::size_t t = 0; t < nb; ++t) y[t * dims + k] += s * row[t][int(ch)];
      }
    }
    for (std::size_t t = 0; t < nb; ++t) {
      const std::size_t j = j0 + t;
      c.norm[j] = std::sqrt(n2[t]);
      float* yj = y + t * dims;
      if (!(c.norm[j] > 0.0) || !std::isfinite(c.norm[j])) {
        std::fill(yj, yj + dims, 0.0f);
        continue;
      }
      double ny = 0.0;
      for (std::size_t k = 0; k < dims; ++k) ny += double(yj[k]) * double(yj[k]);
      ny = std::sqrt(ny);
      if (ny > 0.0 && std::isfinite(ny)) {
        const double inv = 1.0 / ny;
        for (std::size_t k = 0; k < dims; ++k) yj[k] = float(double(yj[k]) * inv);
      } else {  // the sketch cancelled a non-zero column exactly (rare): any direction
        std::fill(yj, yj + dims, 0.0f);
        yj[0] = 1.0f;
      }
      double dn = 0.0;
      for (std::size_t k = 0; k < dims; ++k) dn += double(yj[k]) * double(yj[k]);
      c.dir_norm[j] = std::sqrt(dn);
    }
  });
  for (std::size_t j = 0; j < N; ++j)
    if (!std::isfinite(c.norm[j]))
      fail("cluster_lights: column ", j, " of the reduced matrix has a non-finite entry");
  return c;
}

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

// Exact cost of a partition: sum over clusters of (sum_K |rho|)^2 - |sum_K rho|^2,
// each term clamped at 0 and 0 for singletons. One pass over the matrix in
// row chunks; the chunks depend on R only, so the sum is deterministic.
double exact_cost(const ReducedMatrix& m, const Columns& c, const std::vector<std::uint32_t>& label,
                  std::size_t K) {
  const std::size_t R = m.rows, N = m.cols;
  std::vector<double> w(K, 0.0);
  std::vector<std::size_t> count(K, 0);
  for (std::size_t j = 0; j < N; ++j) {
    w[label[j]] += c.norm[j];
    ++count[label[j]];
  }
  bool any = false;
  for (std::size_t k = 0; k < K; ++k) any = any || (count[k] > 1 && w[k] > 0.0);
  if (!any || R == 0) return 0.0;
  const std::size_t chunks = std::min<std::size_t>(R, 32);
  std::vector<double> sq(chunks * K, 0.0);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t ch) {
    std::vector<glm::dvec3> acc(K);
    double* s = sq.data() + ch * K;
    for (std::size_t i = ch * R / chunks; i < (ch + 1) * R / chunks; ++i) {
      std::fill(acc.begin(), acc.end(), glm::dvec3(0.0));
      const glm::vec3* row = m.rgb.data() + i * N;
      for (std::size_t j = 0; j < N; ++j) acc[label[j]] += glm::dvec3(row[j]);
      for (std::size_t k = 0; k < K; ++k) s[k] += glm::dot(acc[k], acc[k]);
    }
  });
  double cost = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    if (count[k] <= 1) continue;
    double s = 0.0;
    for (std::size_t ch = 0; ch < chunks; ++ch) s += sq[ch * K + k];
    cost += std::max(0.0, w[k] * w[k] - s);
  }
  return cost;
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

// Cost of a cluster in the sketch: (sum w_j |y_j|)^2 - |sum w_j y_j|^2 with
// w_j = |rho_j| and y_j the unit sketched direction (exact when unsketched).
double sketch_cost(const Columns& c, const std::vector<std::uint32_t>& mem,
                   std::vector<double>& v) {
  v.assign(c.dims, 0.0);
  double w = 0.0;
  for (std::uint32_t j : mem) {
    const double wj = c.norm[j];
    const float* d = c.d(j);
    w += wj * c.dir_norm[j];
    for (std::size_t k = 0; k < c.dims; ++k) v[k] += wj * double(d[k]);
  }
  double v2 = 0.0;
  for (double x : v) v2 += x * x;
  return w * w - v2;
}

// Splits `mem` (sorted by index, all of non-zero norm) into mem and `right`
// along a line of large spread: through a random member's farthest member b
// and b's farthest member e (squared distances of directions times norm),
// then kPowerIterations power iterations of the norm-weighted covariance of
// the directions. The cut is the one minimising the summed sketch cost of the
// halves (exact sweep over the sorted projections, O(|K| dims)). False if all directions are equal (no cut
// between distinct projections exists).
bool split_by_cost(const Columns& c, std::vector<std::uint32_t>& mem,
                   std::vector<std::uint32_t>& right, Pcg32& rng) {
  const std::size_t n = mem.size(), dims = c.dims;
  if (n < 2) return false;
  auto farthest = [&](std::uint32_t from, double& dist) {
    const float* f = c.d(from);
    std::uint32_t arg = from;
    dist = 0.0;
    for (std::uint32_t j : mem) {
      const float* d = c.d(j);
      double s = 0.0;
      for (std::size_t k = 0; k < dims; ++k) {
        const double e = double(d[k]) - double(f[k]);
        s += e * e;
      }
      s *= c.norm[j];
      if (s > dist) {
        dist = s;
        arg = j;
      }
    }
    return arg;
  };
  double dist = 0.0;
  const std::uint32_t a = mem[below(rng, n)];
  const std::uint32_t b = farthest(a, dist);
  const std::uint32_t e = farthest(b, dist);
  if (!(dist > 0.0)) return false;
  std::vector<double> line(dims);
  for (std::size_t k = 0; k < dims; ++k) line[k] = double(c.d(e)[k]) - double(c.d(b)[k]);
  {  // sharpen it towards the principal axis of the norm-weighted directions
    std::vector<double> mu(dims, 0.0), next(dims);
    double wsum = 0.0;
    for (std::uint32_t j : mem) {
      const float* d = c.d(j);
      wsum += c.norm[j];
      for (std::size_t k = 0; k < dims; ++k) mu[k] += c.norm[j] * double(d[k]);
    }
    for (double& x : mu) x /= wsum;
    for (int it = 0; it < kPowerIterations; ++it) {
      std::fill(next.begin(), next.end(), 0.0);
      for (std::uint32_t j : mem) {
        const float* d = c.d(j);
        double p = 0.0;
        for (std::size_t k = 0; k < dims; ++k) p += (double(d[k]) - mu[k]) * line[k];
        p *= c.norm[j];
        for (std::size_t k = 0; k < dims; ++k) next[k] += p * (double(d[k]) - mu[k]);
      }
      double n2 = 0.0;
      for (double x : next) n2 += x * x;
      if (!(n2 > 0.0)) break;
      const double inv = 1.0 / std::sqrt(n2);
      for (std::size_t k = 0; k < dims; ++k) line[k] = next[k] * inv;
    }
  }
  std::vector<std::pair<double, std::uint32_t>> order(n);
  std::vector<double> vt(dims, 0.0), vl(dims, 0.0);
  double wt = 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const std::uint32_t j = mem[t];
    const float* d = c.d(j);
    double p = 0.0;
    for (std::size_t k = 0; k < dims; ++k) {
      p += double(d[k]) * line[k];
      vt[k] += c.norm[j] * double(d[k]);
    }
    wt += c.norm[j] * c.dir_norm[j];
    order[t] = {p, j};
  }
  std::sort(order.begin(), order.end());
  double wl = 0.0, best = std::numeric_limits<double>::infinity();
  std::size_t cut = 0;
  for (std::size_t t = 0; t + 1 < n; ++t) {
    const std::uint32_t j = order[t].second;
    const float* d = c.d(j);
    wl += c.norm[j] * c.dir_norm[j];
    for (std::size_t k = 0; k < dims; ++k) vl[k] += c.norm[j] * double(d[k]);
    if (!(order[t].first < order[t + 1].first)) continue;
    double l2 = 0.0, r2 = 0.0;
    for (std::size_t k = 0; k < dims; ++k) {
      const double r = vt[k] - vl[k];
      l2 += vl[k] * vl[k];
      r2 += r * r;
    }
    const double wr = wt - wl, cost = (wl * wl - l2) + (wr * wr - r2);
    if (cost < best) {
      best = cost;
      cut = t + 1;
    }
  }
  if (cut == 0) return false;
  mem.clear();
  right.clear();
  for (std::size_t t = 0; t < n; ++t) (t < cut ? mem : right).push_back(order[t].second);
  std::sort(mem.begin(), mem.end());
  std::sort(right.begin(), right.end());
  return true;
}

std::vector<std::uint32_t> labels_of(const std::vector<std::vector<std::uint32_t>>& members,
                                     std::size_t n) {
  std::vector<std::uint32_t> label(n, 0);
  for (std::size_t k = 0; k < members.size(); ++k)
    for (std::uint32_t j : members[k]) label[j] = std::uint32_t(k);
  return label;
}

}  // namespace

std::vector<Representative> cluster_lights(const ReducedMatrix& m, const ClusterOptions& o,
                                           ClusterStats* stats,
                                           std::vector<std::uint32_t>* cluster_of) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t N = m.cols;
  if (m.rgb.size() != std::size_t(m.rows) * N)
    fail("cluster_lights: reduced matrix has ", m.rgb.size(), " entries, expected ", m.rows,
         " x ", m.cols);
  if (!(o.sampled_fraction >= 0.0f && o.sampled_fraction <= 1.0f))
    fail("cluster_lights: sampled_fraction ", o.sampled_fraction, " is not in [0, 1]");
  if (!(o.uniform_mix >= 0.0f && o.uniform_mix <= 1.0f))
    fail("cluster_lights: uniform_mix ", o.uniform_mix, " is not in [0, 1]");
  ClusterStats st;
  auto finish = [&](std::vector<Representative> reps) {
    st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (stats) *stats = st;
    return reps;
  };
  if (N == 0) {
    if (cluster_of) cluster_of->clear();
    return finish({});
  }
  if (o.clusters == 0) fail("cluster_lights: 0 clusters requested for ", N, " lights");

  const Columns c = measure(m, o);
  std::vector<std::uint32_t> empty, nonzero;
  for (std::size_t j = 0; j < N; ++j) (c.norm[j] > 0.0 ? nonzero : empty).push_back(std::uint32_t(j));
  st.empty_norm_columns = std::uint32_t(empty.size());
  const std::size_t total = std::min<std::size_t>(o.clusters, N);

  std::vector<std::vector<std::uint32_t>> members;
  bool refined = false;
  if (total == N) {  // every light its own cluster: exact
    for (std::size_t j = 0; j < N; ++j) members.push_back({std::uint32_t(j)});
  } else if (total == 1) {
    members.emplace_back(N);
    std::iota(members[0].begin(), members[0].end(), 0u);
  } else {
    if (!empty.empty()) members.push_back(empty);
    const std::size_t budget = total - members.size();  // clusters for the non-zero columns
    if (nonzero.size() <= budget) {
      for (std::uint32_t j : nonzero) members.push_back({j});
    } else {
      const std::vector<double> a = seed_weights(m, c);
      const double want = std::round(double(o.sampled_fraction) * double(o.clusters));
      const std::size_t count = std::clamp<std::size_t>(std::size_t(want), 1, budget);
      Pcg32 rng(o.seed, kStreamSeeds);
      const std::vector<std::uint32_t> seeds = pick_seeds(nonzero, a, c, count, rng);
      std::vector<double> mass(seeds.size());
      {
        double A = 0.0, W = 0.0;
        for (std::uint32_t j : nonzero) {
          A += a[j];
          W += c.norm[j];
        }
        for (std::size_t s = 0; s < seeds.size(); ++s) {
          const std::uint32_t j = seeds[s];
          mass[s] = a[j] > 0.0 ? std::min(W, c.norm[j] * A / (double(seeds.size()) * a[j])) : W;
        }
      }
      const std::vector<std::uint32_t> near = nearest_seed(c, nonzero, seeds, mass);
      const std::size_t first = members.size();
      members.resize(first + seeds.size());
      std::vector<char> is_seed(N, 0);
      for (std::size_t s = 0; s < seeds.size(); ++s) is_seed[seeds[s]] = 1;
      std::size_t s_next = 0;
      for (std::size_t t = 0; t < nonzero.size(); ++t) {
        const std::uint32_t j = nonzero[t];
        if (is_seed[j]) {  // a seed keeps itself (seeds are sorted like nonzero)
          members[first + s_next++].push_back(j);
        } else {
          members[first + near[t]].push_back(j);
        }
      }
    }
  }
  const double cost_sampling =
      total == N ? 0.0 : exact_cost(m, c, labels_of(members, N), members.size());

  if (members.size() < total) {
    refined = true;
    // Refinement: split the cluster of largest (sketch) cost.
    double wsum = 0.0;
    for (double x : c.norm) wsum += x;
    const double tol = 1e-12 * wsum * wsum;
    std::priority_queue<std::pair<double, std::uint32_t>> heap;
    std::vector<double> scratch;
    const std::size_t first_nonzero = empty.empty() ? 0 : 1;
    for (std::size_t k = first_nonzero; k < members.size(); ++k) {
      if (members[k].size() < 2) continue;
      const double cost = sketch_cost(c, members[k], scratch);
      if (cost > tol) heap.push({cost, std::uint32_t(k)});
    }
    Pcg32 rng(o.seed, kStreamSplit);
    std::vector<std::uint32_t> right;
    while (members.size() < total && !heap.empty()) {
      const std::uint32_t k = heap.top().second;
      heap.pop();
      if (!split_by_cost(c, members[k], right, rng)) continue;
      members.push_back(right);
      for (std::size_t id : {std::size_t(k), members.size() - 1}) {
        if (members[id].size() < 2) continue;
        const double cost = sketch_cost(c, members[id], scratch);
        if (cost > tol) heap.push({cost, std::uint32_t(id)});
      }
    }
    // Nothing left to gain in the reduced matrix: halve the largest clusters
    // (ties: the lowest cluster index) by light index.
    if (members.size() < total) {
      std::priority_queue<std::pair<std::size_t, std::uint32_t>> by_size;
      for (std::size_t k = 0; k < members.size(); ++k)
        if (members[k].size() > 1) by_size.push({members[k].size(), ~std::uint32_t(k)});
      while (members.size() < total) {
        const std::uint32_t k = ~by_size.top().second;
        by_size.pop();
        std::vector<std::uint32_t>& mem = members[k];
        const std::size_t half = mem.size() / 2;
        std::vector<std::uint32_t> upper(mem.begin() + std::ptrdiff_t(half), mem.end());
        mem.resize(half);
        members.push_back(std::move(upper));
        for (std::size_t id : {std::size_t(k), members.size() - 1})
          if (members[id].size() > 1) by_size.push({members[id].size(), ~std::uint32_t(id)});
      }
    }
  }
  std::vector<std::uint32_t> label = labels_of(members, N);
  st.clusters = std::uint32_t(members.size());
  st.cost_sampling = cost_sampling;
  st.cost_final = refined ? exact_cost(m, c, label, members.size()) : cost_sampling;

  // Representatives.
  std::vector<Representative> reps(members.size());
  Pcg32 rng(o.seed, kStreamPick);
  const double u = o.uniform_mix;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::vector<std::uint32_t>& mem = members[k];
    const std::size_t n = mem.size();
    if (n == 1) {
      reps[k] = {mem[0], 1.0f};
      continue;
    }
    double w = 0.0;
    for (std::uint32_t j : mem) w += c.norm[j];
    const double t = uniform53(rng);
    if (!(w > 0.0)) {
      reps[k] = {mem[std::min(n - 1, std::size_t(t * double(n)))], float(n)};
      continue;
    }
    double acc = 0.0, p_pick = 0.0;
    std::uint32_t pick = mem[0];
    for (std::uint32_t j : mem) {
      const double p = (1.0 - u) * c.norm[j] / w + u / double(n);
      if (p <= 0.0) continue;
      pick = j;  // the last j with p > 0 if rounding leaves t past the end
      p_pick = p;
      acc += p;
      if (t < acc) break;
    }
    reps[k] = {pick, float(1.0 / p_pick)};
  }
  if (cluster_of) *cluster_of = std::move(label);
  return finish(std::move(reps));
}

}  // namespace vsl
