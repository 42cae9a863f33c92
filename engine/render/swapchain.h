// The window's swapchain: images the renderer's resolved frame is blitted into (so they need
// TRANSFER_DST usage, not colour attachment), in a UNORM format so that the window shows the
// same bytes the headless path writes to PNG. One "render done" semaphore per image, since an
// image's previous present may still wait on its semaphore when the next frame is submitted.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "render/gpu_context.h"

namespace shaker::render {

class Swapchain {
 public:
  // `width` and `height` are the window's framebuffer size, used when the surface leaves the
  // extent to the application. Throws shaker::Error when the surface cannot take blits.
  Swapchain(const GpuContext& gpu, int width, int height);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Recreates for a new size (the device must be idle).
  void recreate(int width, int height);

  VkSwapchainKHR handle() const { return swapchain_; }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  VkImage image(uint32_t i) const { return images_[i]; }
  VkSemaphore render_done(uint32_t i) const { return render_done_[i]; }

 private:
  void create(int width, int height, VkSwapchainKHR old);
  void destroy_semaphores();

  const GpuContext& gpu_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkExtent2D extent_{0, 0};
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> render_done_;
};

}  // namespace shaker::render
