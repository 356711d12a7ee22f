#include "gpu/huge_pages.h"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "gpu/context.h"

namespace vsl {

void advise_huge_pages(Context& ctx, VkDeviceMemory memory, VkDeviceSize size, uint32_t type_index) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr VkDeviceSize kHuge = VkDeviceSize(2) << 20;
  if (ctx.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU || size < 2 * kHuge) return;
  if (!(ctx.memory_flags(type_index) & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)) return;
  void* p = nullptr;
  if (vkMapMemory(ctx.device(), memory, 0, VK_WHOLE_SIZE, 0, &p) != VK_SUCCESS || !p) return;
  // The whole huge pages inside the mapping (madvise wants aligned ranges).
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + size) & ~std::uintptr_t(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // advice only
  vkUnmapMemory(ctx.device(), memory);
#else
  (void)ctx, (void)memory, (void)size, (void)type_index;
#endif
}

}  // namespace vsl
