// Dear ImGui on the viewer's window: the GLFW and Vulkan backends Debian's
// libimgui-dev ships, drawn inside the presenter's render pass.
#pragma once

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

struct GLFWwindow;

namespace vsl {

class Gui {
 public:
  Gui(Context& ctx, GLFWwindow* window, VkRenderPass pass, uint32_t min_images, uint32_t images);
  ~Gui();
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;

  void begin_frame();
  void end_frame();                    // builds the draw data
  void record(VkCommandBuffer cb);     // inside the render pass
  void set_min_image_count(uint32_t n);
  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  DescriptorPool pool_;
  bool frame_open_ = false;
};

}  // namespace vsl
