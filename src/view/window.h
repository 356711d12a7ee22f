// A GLFW window for Vulkan (no client API) and the input the viewer reads
// from it. GLFW errors become vsl::Error with GLFW's own description.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace vsl {

class Window {
 public:
  Window(int width, int height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  static std::vector<const char*> instance_extensions();
  VkSurfaceKHR create_surface(VkInstance instance) const;

  bool should_close() const;
  void request_close();
  void framebuffer_size(int& w, int& h) const;
  void resize(int w, int h);
  // Scroll accumulated since the last call (set by GLFW's callback).
  float take_scroll();

 private:
  GLFWwindow* window_ = nullptr;
  float scroll_ = 0.0f;
};

}  // namespace vsl
