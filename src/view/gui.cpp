#include "view/gui.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "gpu/check.h"

namespace vsl {

namespace {
void check_vk(VkResult r) {
  if (r != VK_SUCCESS) vk_fail(r, "ImGui Vulkan backend", __FILE__, __LINE__);
}
}  // namespace

Gui::Gui(Context& ctx, GLFWwindow* window, VkRenderPass pass, uint32_t min_images, uint32_t images) {
  VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  pi.maxSets = 8;
  pi.poolSizeCount = 1;
  pi.pPoolSizes = &size;
  VkDescriptorPool pool;
  VK_CHECK(vkCreateDescriptorPool(ctx.device(), &pi, nullptr, &pool));
  pool_ = DescriptorPool(ctx.device(), pool);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini dropped in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForVulkan(window, true);
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = ctx.instance();
  info.PhysicalDevice = ctx.physical();
  info.Device = ctx.device();
  info.QueueFamily = ctx.queue_family();
  info.Queue = ctx.queue();
  info.DescriptorPool = pool_;
  info.MinImageCount = min_images;
  info.ImageCount = images < min_images ? min_images : images;
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = check_vk;
  ImGui_ImplVulkan_Init(&info, pass);
  ctx.submit_and_wait([](VkCommandBuffer cb) { ImGui_ImplVulkan_CreateFontsTexture(cb); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Gui::~Gui() {
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Gui::begin_frame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  frame_open_ = true;
}

void Gui::end_frame() {
  if (!frame_open_) return;
  ImGui::Render();
  frame_open_ = false;
}

void Gui::record(VkCommandBuffer cb) {
  ImDrawData* d = ImGui::GetDrawData();
  if (d) ImGui_ImplVulkan_RenderDrawData(d, cb);
}

void Gui::set_min_image_count(uint32_t n) { ImGui_ImplVulkan_SetMinImageCount(n); }
bool Gui::wants_mouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Gui::wants_keyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace vsl
