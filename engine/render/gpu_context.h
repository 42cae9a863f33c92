// The Vulkan instance, the chosen physical device, its logical device and queue (issue 4:
// Vulkan 1.2+, prefer a discrete GPU, fall back to lavapipe, or force one by name). One context
// serves the headless path and the window alike; the window adds its surface extensions and a
// surface factory, and the device chosen must then be able to present to that surface.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/validation.h"

namespace shaker::render {

struct GpuOptions {
  // "" chooses automatically; "lavapipe" (or "llvmpipe", "cpu") forces Mesa's CPU driver;
  // anything else is matched case-insensitively against the device names.
  std::string device;
  // Enable VK_LAYER_KHRONOS_validation with a debug messenger collecting into validation_log().
  bool validation = false;
  std::vector<std::string> instance_extensions;
  // Creates the surface the device must present to (the window path); empty for headless.
  std::function<VkSurfaceKHR(VkInstance)> make_surface;
};

// A host-visible, persistently mapped buffer (all the renderer needs: the data is rewritten
// every frame and lavapipe's memory is host memory anyway).
struct GpuBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  void* mapped = nullptr;
  VkDeviceSize size = 0;
};

struct GpuImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
};

class GpuContext {
 public:
  // Throws shaker::Error: no Vulkan driver (naming mesa-vulkan-drivers), no device matching
  // `device` (listing those present), no device of Vulkan 1.2, validation layer missing.
  explicit GpuContext(const GpuOptions& options);
  ~GpuContext();
  GpuContext(const GpuContext&) = delete;
  GpuContext& operator=(const GpuContext&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  VkCommandPool command_pool() const { return pool_; }
  VkSurfaceKHR surface() const { return surface_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  std::string device_name() const { return properties_.deviceName; }
  bool is_cpu_device() const;
  // Null when validation is off.
  const ValidationLog* validation_log() const { return validation_.get(); }
  ValidationLog* validation_log() { return validation_.get(); }
  // The same log, kept alive past the context: the messages raised while it is destroyed (the
  // layer's object tracking reports every Vulkan object left undestroyed) arrive after ~GpuContext.
  std::shared_ptr<const ValidationLog> shared_validation_log() const { return validation_; }

  GpuBuffer create_buffer(VkDeviceSize size, VkBufferUsageFlags usage) const;
  void destroy(GpuBuffer& b) const;
  // A 2D device-local image with a view of `aspect`.
  GpuImage create_image(uint32_t width, uint32_t height, VkFormat format,
                        VkSampleCountFlagBits samples, VkImageUsageFlags usage,
                        VkImageAspectFlags aspect) const;
  void destroy(GpuImage& i) const;
  // The first format of `candidates` whose optimal tiling supports `features`, or UNDEFINED.
  VkFormat first_supported(const std::vector<VkFormat>& candidates,
                           VkFormatFeatureFlags features) const;

  // Records with `record` into a one-off command buffer, submits and waits.
  void run_once(const std::function<void(VkCommandBuffer)>& record) const;

 private:
  void create_instance(const GpuOptions& options);
  void choose_device(const std::string& wanted);
  void create_device();
  void release();
  uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
  // Device memory of a type with `flags` that meets `req` (buffers and images alike).
  VkDeviceMemory allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) const;

  std::shared_ptr<ValidationLog> validation_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDevice device_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
};

// Records a layout transition of the first mip level and layer of `image`.
void image_barrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                   VkImageLayout from, VkImageLayout to, VkAccessFlags src_access,
                   VkAccessFlags dst_access, VkPipelineStageFlags src_stage,
                   VkPipelineStageFlags dst_stage);

// Throws shaker::Error "<what> failed: VK_ERROR_..." unless r is VK_SUCCESS.
void vk_check(VkResult r, const char* what);
const char* vk_result_name(VkResult r);

}  // namespace shaker::render
