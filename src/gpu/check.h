// Vulkan error checks. They stay on in release builds and name the VkResult
// and the call site. Three kinds (nvpro_core's split): fatal (VK_CHECK throws
// a vsl::Error that ends the command cleanly), returned (vk_ok), tolerated
// (callers compare the VkResult themselves, e.g. VK_ERROR_OUT_OF_DATE_KHR).
#pragma once

#include <vulkan/vulkan.h>

#include "core/error.h"

namespace vsl {

const char* vk_result_name(VkResult r);

[[noreturn]] void vk_fail(VkResult r, const char* call, const char* file, int line);

}  // namespace vsl

#define VK_CHECK(call)                                                   \
  do {                                                                   \
    VkResult vk_check_result_ = (call);                                  \
    if (vk_check_result_ != VK_SUCCESS)                                  \
      ::vsl::vk_fail(vk_check_result_, #call, __FILE__, __LINE__);       \
  } while (0)
