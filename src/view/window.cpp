#include "view/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "core/error.h"
#include "gpu/check.h"

namespace vsl {

namespace {

std::string g_glfw_error;

void on_glfw_error(int, const char* what) { g_glfw_error = what ? what : "unknown GLFW error"; }

void on_scroll(GLFWwindow* w, double, double dy) {
  auto* self = static_cast<float*>(glfwGetWindowUserPointer(w));
  if (self) *self += float(dy);
}

}  // namespace

Window::Window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    fail("view: cannot open a window: ", g_glfw_error.empty() ? "GLFW failed to start" : g_glfw_error,
         " (no display? run it under xvfb-run -a, or use 'vsl render')");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    fail("view: GLFW finds no Vulkan loader that can present to this display");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    fail("view: cannot create a ", width, "x", height, " window: ", g_glfw_error);
  }
  glfwSetWindowUserPointer(window_, &scroll_);
  glfwSetScrollCallback(window_, on_scroll);  // before ImGui, which chains to it
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> Window::instance_extensions() {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names) fail("view: GLFW lists no Vulkan surface extensions: ", g_glfw_error);
  return std::vector<const char*>(names, names + n);
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR s = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &s));
  return s;
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::framebuffer_size(int& w, int& h) const { glfwGetFramebufferSize(window_, &w, &h); }
void Window::resize(int w, int h) { glfwSetWindowSize(window_, w, h); }

float Window::take_scroll() {
  const float s = scroll_;
  scroll_ = 0.0f;
  return s;
}

}  // namespace vsl
