#include "gpu/check.h"

#include <cstring>

namespace vsl {

const char* vk_result_name(VkResult r) {
  switch (r) {
#define VSL_CASE(x) case x: return #x;
    VSL_CASE(VK_SUCCESS)
    VSL_CASE(VK_NOT_READY)
    VSL_CASE(VK_TIMEOUT)
    VSL_CASE(VK_EVENT_SET)
    VSL_CASE(VK_EVENT_RESET)
    VSL_CASE(VK_INCOMPLETE)
    VSL_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    VSL_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    VSL_CASE(VK_ERROR_INITIALIZATION_FAILED)
    VSL_CASE(VK_ERROR_DEVICE_LOST)
    VSL_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    VSL_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    VSL_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    VSL_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    VSL_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    VSL_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    VSL_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    VSL_CASE(VK_ERROR_FRAGMENTED_POOL)
    VSL_CASE(VK_ERROR_UNKNOWN)
    VSL_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    VSL_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    VSL_CASE(VK_ERROR_FRAGMENTATION)
    VSL_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    VSL_CASE(VK_PIPELINE_COMPILE_REQUIRED)
    VSL_CASE(VK_ERROR_SURFACE_LOST_KHR)
    VSL_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    VSL_CASE(VK_SUBOPTIMAL_KHR)
    VSL_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    VSL_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
    VSL_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef VSL_CASE
    default: return "VK_RESULT_UNKNOWN";
  }
}

void vk_fail(VkResult r, const char* call, const char* file, int line) {
  const char* base = std::strrchr(file, '/');
  // The two a user can act on get plain words first.
  if (r == VK_ERROR_DEVICE_LOST)
    fail("the GPU device was lost (VK_ERROR_DEVICE_LOST from ", call, " at ", base ? base + 1 : file, ":", line,
         "): the driver reset or crashed; nothing was written");
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    fail("out of ", r == VK_ERROR_OUT_OF_DEVICE_MEMORY ? "GPU" : "host", " memory (", vk_result_name(r), " from ", call,
         "): use fewer lights, rows or a smaller --res or --shadow-res");
  fail("Vulkan error ", vk_result_name(r), " (", int(r), ") from ", call, " at ",
       base ? base + 1 : file, ":", line);
}

}  // namespace vsl
