// Deterministic sample sequences that give the same bits on the CPU and the
// GPU: integer hashing only (PCG output permutation), then a rotated R3
// low-discrepancy sequence (Roberts 2018) for stratification.
#ifndef VSL_SHARED_RANDOM_H
#define VSL_SHARED_RANDOM_H

#include "shared/lang.h"

VSL_BEGIN

// PCG-RXS-M-XS 32-bit permutation (Jarzynski and Olano 2020, "hash_pcg").
VSL_INLINE uint hash_u32(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

VSL_INLINE uint hash_combine(uint a, uint b) { return hash_u32(a ^ (hash_u32(b) + 0x9e3779b9u)); }

// [0, 1) from the top 24 bits: exact in float32, never 1.
VSL_INLINE float u32_to_unit(uint v) { return float(v >> 8u) * (1.0f / 16777216.0f); }

// A per-(stream, index) random offset in [0,1)^3.
VSL_INLINE vec3 hash_unit3(uint stream) {
  uint a = hash_u32(stream);
  uint b = hash_u32(a);
  uint c = hash_u32(b);
  return vec3(u32_to_unit(a), u32_to_unit(b), u32_to_unit(c));
}

// Point k of the R3 sequence rotated by `offset` (Cranley-Patterson).
// Fixed-point arithmetic keeps it bit-identical on both sides.
VSL_INLINE vec3 r3_point(uint k, vec3 offset) {
  // 2^32 / phi3^i for phi3 = 1.2207440846 (the plastic-like constant of R3).
  uint ax = k * 3518319155u;
  uint ay = k * 2882110345u;
  uint az = k * 2360945575u;
  vec3 base = vec3(u32_to_unit(ax), u32_to_unit(ay), u32_to_unit(az));
  vec3 s = base + offset;
  return s - floor(s);
}

VSL_END

#endif
