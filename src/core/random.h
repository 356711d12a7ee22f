// Random numbers: PCG32 (O'Neill 2014) seeded per stream, so results depend on
// the seed and the stream index only, never on thread scheduling.
#pragma once

#include <cstdint>

namespace vsl {

// SplitMix64 (Steele et al. 2014): a strong 64-bit mix, for deriving
// independent seeds from (seed, pass, pixel) tuples.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

class Pcg32 {
 public:
  explicit Pcg32(std::uint64_t seed = 1, std::uint64_t stream = 0) {
    inc_ = (stream << 1u) | 1u;
    state_ = 0;
    next();
    state_ += seed;
    next();
  }
  std::uint32_t next() {
    std::uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    std::uint32_t xorshifted = std::uint32_t(((old >> 18u) ^ old) >> 27u);
    std::uint32_t rot = std::uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }
  // Uniform in [0, 1): 24 random bits, never 1.0f.
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t inc_ = 1;
};

}  // namespace vsl
