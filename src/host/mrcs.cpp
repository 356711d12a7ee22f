// MRCS clustering (see mrcs.h for the algorithm and the choices made): the
// phases in order (mrcs_internal.h), then the representatives.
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

#include "host/mrcs_internal.h"

namespace vsl {

using namespace mrcs_detail;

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

