// MRCS: one pass over the reduced matrix (norms, the sketch), exact costs.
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


std::vector<std::uint32_t> labels_of(const std::vector<std::vector<std::uint32_t>>& members,
                                     std::size_t n) {
  std::vector<std::uint32_t> label(n, 0);
  for (std::size_t k = 0; k < members.size(); ++k)
    for (std::uint32_t j : members[k]) label[j] = std::uint32_t(k);
  return label;
}


}  // namespace vsl::mrcs_detail
