// gpu/huge_pages.h: on a CPU device a large host-visible allocation is
// advised to the kernel for transparent huge pages (the "hg" flag of its
// mapping in /proc/self/smaps), a small one is not, and both work as memory.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gpu/context.h"
#include "gpu/resources.h"
#include "support/gpu.h"

namespace vsl {
namespace {

// The VmFlags of the mapping that holds address p, or "" if none does.
std::string vm_flags_at(const void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line.substr(8);
  }
  return "";
}

bool has_flag(const std::string& flags, const char* f) { return (" " + flags + " ").find(std::string(" ") + f + " ") != std::string::npos; }

TEST(HugePages, LargeHostMemoryOfACpuDeviceIsAdvised) {
  auto ctx = test::make_test_context();
  if (ctx->properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) GTEST_SKIP() << "not a CPU device";
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage/enabled")) GTEST_SKIP() << "no THP";
  const VkDeviceSize big = VkDeviceSize(16) << 20;
  Buffer large(*ctx, big, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  Buffer small(*ctx, 64 << 10, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  ASSERT_NE(large.mapped(), nullptr);
  // The middle of the large one lies in a whole 2 MiB page, which was advised.
  const char* middle = static_cast<const char*>(large.mapped()) + big / 2;
  EXPECT_TRUE(has_flag(vm_flags_at(middle), "hg")) << vm_flags_at(middle);
  EXPECT_FALSE(has_flag(vm_flags_at(small.mapped()), "hg")) << vm_flags_at(small.mapped());
  // Still plain memory: written and read back.
  std::memset(large.mapped(), 0x5a, big);
  EXPECT_EQ(static_cast<const unsigned char*>(large.mapped())[big - 1], 0x5a);
  EXPECT_EQ(ctx->validation_messages(), 0);
}

}  // namespace
}  // namespace vsl
