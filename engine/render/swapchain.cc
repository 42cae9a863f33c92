#include "render/swapchain.h"

#include <algorithm>

#include "core/error.h"

namespace shaker::render {

namespace {

VkSurfaceFormatKHR choose_format(const std::vector<VkSurfaceFormatKHR>& formats) {
  for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
    for (const VkSurfaceFormatKHR& f : formats) {
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
    }
  }
  return formats.front();
}

}  // namespace

Swapchain::Swapchain(const GpuContext& gpu, int width, int height) : gpu_(gpu) {
  if (gpu.surface() == VK_NULL_HANDLE) throw Error("a swapchain needs a window surface");
  create(width, height, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
  destroy_semaphores();
  if (swapchain_) vkDestroySwapchainKHR(gpu_.device(), swapchain_, nullptr);
}

void Swapchain::recreate(int width, int height) {
  destroy_semaphores();
  VkSwapchainKHR old = swapchain_;
  swapchain_ = VK_NULL_HANDLE;
  create(width, height, old);
  vkDestroySwapchainKHR(gpu_.device(), old, nullptr);
}

void Swapchain::destroy_semaphores() {
  for (VkSemaphore s : render_done_) vkDestroySemaphore(gpu_.device(), s, nullptr);
  render_done_.clear();
}

void Swapchain::create(int width, int height, VkSwapchainKHR old) {
  VkPhysicalDevice pd = gpu_.physical_device();
  VkSurfaceKHR surface = gpu_.surface();
  VkSurfaceCapabilitiesKHR caps;
  vk_check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps),
           "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    throw Error("the window's surface cannot be a blit destination on '" + gpu_.device_name() +
                "'");
  }
  uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &n, formats.data());
  if (formats.empty()) throw Error("the window's surface offers no formats");
  const VkSurfaceFormatKHR format = choose_format(formats);

  if (caps.currentExtent.width != 0xFFFFFFFFu) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(uint32_t(std::max(width, 1)), caps.minImageExtent.width,
                               caps.maxImageExtent.width);
    extent_.height = std::clamp(uint32_t(std::max(height, 1)), caps.minImageExtent.height,
                                caps.maxImageExtent.height);
  }
  uint32_t count = std::max(caps.minImageCount + 1, 2u);
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

  VkSwapchainCreateInfoKHR info{};
  info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
  info.surface = surface;
  info.minImageCount = count;
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent_;
  info.imageArrayLayers = 1;
  info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha &
                                                          -caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // the one mode every surface has
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  vk_check(vkCreateSwapchainKHR(gpu_.device(), &info, nullptr, &swapchain_),
           "vkCreateSwapchainKHR");
  format_ = format.format;
  vkGetSwapchainImagesKHR(gpu_.device(), swapchain_, &n, nullptr);
  images_.resize(n);
  vkGetSwapchainImagesKHR(gpu_.device(), swapchain_, &n, images_.data());
  VkSemaphoreCreateInfo s{};
  s.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
  render_done_.resize(n);
  for (VkSemaphore& sem : render_done_) {
    vk_check(vkCreateSemaphore(gpu_.device(), &s, nullptr, &sem), "vkCreateSemaphore");
  }
}

}  // namespace shaker::render
