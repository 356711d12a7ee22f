// MRCS clustering's internals (host/mrcs.h has the algorithm): the column
// measurements every phase reads, and the phases' entry points, one file
// each: mrcs_columns.cpp (norms, sketch, costs), mrcs_sampling.cpp (the
// sampling phase: seeds and their assignment), mrcs_splitting.cpp (the
// refinement's cost splits), mrcs.cpp (the orchestration and the
// representatives).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstdint>
#include <vector>

#include "core/random.h"
#include "host/mrcs.h"

namespace vsl::mrcs_detail {

// Independent random streams of one seed, one per use.
constexpr std::uint64_t kStreamSketch = 0x51;
constexpr std::uint64_t kStreamSeeds = 0x52;
constexpr std::uint64_t kStreamSplit = 0x53;
constexpr std::uint64_t kStreamPick = 0x54;

constexpr std::size_t kColumnBlock = 256;  // columns per task of a column pass
constexpr std::size_t kTile = 8;           // seeds per register tile of the assignment
constexpr int kPowerIterations = 2;         // refining the line of a split

// Uniform in (0, 1) with 53 random bits.
inline double uniform53(Pcg32& rng) {
  const std::uint64_t hi = rng.next() >> 5, lo = rng.next() >> 6;  // 27 + 26 bits
  return (double((hi << 26) | lo) + 0.5) * 0x1p-53;
}

// Uniform integer in [0, n), n >= 1.
inline std::size_t below(Pcg32& rng, std::size_t n) {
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


Columns measure(const ReducedMatrix& m, const ClusterOptions& o);

std::vector<double> seed_weights(const ReducedMatrix& m, const Columns& c);

double exact_cost(const ReducedMatrix& m, const Columns& c, const std::vector<std::uint32_t>& label,
                  std::size_t K);

std::vector<std::uint32_t> labels_of(const std::vector<std::vector<std::uint32_t>>& members,
                                     std::size_t n);

std::vector<std::uint32_t> pick_seeds(const std::vector<std::uint32_t>& cand,
                                      const std::vector<double>& a, const Columns& c,
                                      std::size_t count, Pcg32& rng);

std::vector<std::uint32_t> nearest_seed(const Columns& c, const std::vector<std::uint32_t>& cols,
                                        const std::vector<std::uint32_t>& seeds,
                                        const std::vector<double>& mass);

double sketch_cost(const Columns& c, const std::vector<std::uint32_t>& mem,
                   std::vector<double>& v);

bool split_by_cost(const Columns& c, std::vector<std::uint32_t>& mem,
                   std::vector<std::uint32_t>& right, Pcg32& rng);

}  // namespace vsl::mrcs_detail
