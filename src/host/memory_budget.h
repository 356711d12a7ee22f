// Refusing work that cannot fit, before it starts (issue 8: "more lights than
// memory allows: batch or refuse cleanly, never crash"). The estimate counts
// what the host holds at its peak: traced records, packed lights, the k-NN
// index, and MRCS's reduced matrix.
#pragma once

#include <cstdint>

namespace vsl {

// Bytes the host needs for `lights` virtual lights and `rows` MRCS rows.
std::uint64_t host_bytes_for(std::uint64_t lights, std::uint64_t rows);

// Physical memory of this machine (0 if unknown).
std::uint64_t physical_memory_bytes();

// Throws vsl::Error naming the flags when the estimate exceeds 80 % of the
// physical memory.
void check_host_memory(std::uint64_t lights, std::uint64_t rows);

}  // namespace vsl
