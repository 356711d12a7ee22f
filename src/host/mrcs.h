// Matrix row-column sampling, the clustering step (docs/method.md section 5;
// Hasan, Pellacini and Bala 2007): split the N columns of the reduced matrix
// (R sampled pixels x N lights) into C clusters of small cost and pick one
// weighted representative light per cluster, so that
//   sum over representatives of weight * (full column of the light)
// is an unbiased estimate of the brute-force image (the sum of all columns).
//
// Algorithm (details in mrcs.cpp):
//  1. Column norms |rho_j| in double. Columns of zero norm ("empty" columns:
//     lights that reach none of the sampled pixels) form one cluster of their
//     own, counted in C, whose representative is picked uniformly (weight =
//     its size). The other C' = C - 1 clusters hold the non-zero columns.
//     (Exception: C == 1 puts every column in one cluster.)
//  2. Sampling phase: round(sampled_fraction * C) seeds (clamped to [1, C'])
//     drawn without replacement with probability proportional to
//     a_j = |rho_j| sum_k |rho_k| - rho_j . sum_k rho_k (weighted reservoir
//     keys); if fewer than that many a_j are positive, the rest proportional
//     to |rho_j|. Every non-zero column joins the seed s that minimises the
//     distance |a||b| - a.b to the seed scaled by 1 / (S p_s), the mass it
//     stands for (S seeds, p_s = a_s / sum_k a_k its draw probability):
//     d(j, s) = |rho_j| m_s (1 - cos(rho_j, rho_s)), m_s = |rho_s| / (S p_s)
//     capped at W = sum_k |rho_k| (and W for a seed with a_s == 0). Without
//     the scaling, seeds of small norm swallow most columns and the clusters
//     come out worse than a random partition. A seed always keeps itself, so
//     no cluster is empty. A drawn column whose direction is
//     bitwise that of an earlier seed is skipped (it would duplicate a cluster).
//  3. Refinement: repeatedly split the cluster of largest cost
//     cost(K) = (sum_K |rho_j|)^2 - |sum_K rho_j|^2 until C clusters, or no
//     cluster with a positive cost can be split. A split projects the
//     cluster's directions on a line of large spread (from a random member
//     a: the member b farthest from a, the member e farthest from b, with
//     squared distances of directions weighted by norm; the line b-e is then
//     sharpened by two power iterations of the norm-weighted covariance, i.e.
//     towards the principal axis) and cuts at the point of that line that
//     minimises the summed cost of the two halves (an exact sweep over the
//     sorted projections, never between equal projections, so identical
//     or parallel columns are never separated by a cost split). If clusters
//     are still missing after that (all costs zero: identical / parallel
//     columns, empty columns), the largest clusters are halved by light index
//     until C clusters, so the count is min(C, N) and the budget of
//     representatives is used to stratify what the reduced matrix cannot see.
//  4. Representatives: in cluster K, light j with probability
//     p_j = (1 - u) |rho_j| / sum_K |rho_k| + u / |K|  (u = uniform_mix), or
//     1 / |K| where sum_K |rho_k| == 0; weight 1 / p_j (exactly 1 for a
//     singleton). Unbiased for every u in [0, 1] except C == 1 with u == 0
//     and empty columns present (those are then never picked).
//
// Directions, the seed assignment and the split decisions of steps 2-3 use a
// sketch of the columns: when 3R > sketch_dims the unit directions are
// mapped to sketch_dims dimensions by a balanced signed hash (count sketch,
// a random linear map that preserves inner products in expectation; one add
// per matrix entry) and renormalised, otherwise they are used exactly. Norms, a_j and the
// reported costs are always exact. Cost: O(RN) for the passes over the
// matrix, O(N * seeds * sketch_dims) for the assignment, O(|K| sketch_dims
// log |K|) per split. Memory: N * min(3R, sketch_dims) floats.
//
// Deterministic for a seed: independent of the thread count, and of the CPU
// (the assignment kernel has an AVX2 clone, but ISO C++ mode keeps
// -ffp-contract=off, so both clones do the same float operations).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace vsl {

// The reduced matrix: R rows (sampled pixels) x N columns (lights), RGB.
// Column j is rho_j in R^{3R}; stored row-major: value(row i, light j) at
// rgb[i * N + j].
struct ReducedMatrix {
  std::uint32_t rows = 0, cols = 0;
  std::vector<glm::vec3> rgb;
};

struct Representative {
  std::uint32_t light;  // column index
  float weight;         // 1 / (probability of picking it in its cluster)
};

struct ClusterOptions {
  std::uint32_t clusters = 300;  // C >= 1
  std::uint64_t seed = 1;
  float sampled_fraction = 0.5f;  // share of clusters made by the sampling phase, [0, 1]
  float uniform_mix = 0.05f;      // u of the defensive mixture, [0, 1]
  std::uint32_t sketch_dims = 64;  // sketch size for 3R > sketch_dims; 0: always exact
};

struct ClusterStats {
  std::uint32_t clusters = 0;            // == representatives.size() == min(C, N)
  std::uint32_t empty_norm_columns = 0;  // columns with |rho_j| == 0
  double cost_sampling = 0.0;  // exact cost of the partition after the sampling phase
  double cost_final = 0.0;     // exact cost of the returned partition (<= cost_sampling)
  double seconds = 0.0;        // wall time of cluster_lights
};

// Returns one representative per cluster; representative k stands for
// cluster k. cols == 0 returns an empty vector (stats zeroed). Throws
// vsl::Error for rgb.size() != rows * cols, clusters == 0 (with cols > 0),
// sampled_fraction or uniform_mix outside [0, 1], or a non-finite matrix
// entry. rows == 0 is allowed (every column is empty). If cluster_of is given
// it receives, for every light, the index of its cluster (= representative).
std::vector<Representative> cluster_lights(const ReducedMatrix& m, const ClusterOptions& o,
                                           ClusterStats* stats = nullptr,
                                           std::vector<std::uint32_t>* cluster_of = nullptr);

}  // namespace vsl
