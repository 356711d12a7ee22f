// Transparent huge pages for large allocations of a CPU Vulkan device
// (lavapipe), whose device memory is plain host memory. The first touch of
// fresh memory page-faults every 4 KiB; on a 2-core VM that cost about 2.5 s
// of CPU per GiB, more than a shadow pass's clear of the same memory, and
// with huge pages about a twenty-fifth (tools/first_touch.py). The
// kernel's default mode ("madvise") grants them only to ranges that ask.
#pragma once

#include <vulkan/vulkan.h>

namespace vsl {

class Context;

// On a CPU device, for a host-visible allocation of at least 4 MiB: asks the
// kernel to back the whole 2 MiB pages inside it with huge pages, before
// anything touches it. Elsewhere (a GPU, a small or device-only allocation,
// a kernel without THP) it does nothing; it never fails.
void advise_huge_pages(Context& ctx, VkDeviceMemory memory, VkDeviceSize size, uint32_t type_index);

}  // namespace vsl
