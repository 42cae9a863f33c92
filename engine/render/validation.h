// The Khronos validation layer's messages, collected rather than printed: the debug messenger
// (also chained into instance creation, so vkCreateInstance itself is checked) appends every
// warning and error to a log that tests assert empty. Advisories we accept are filtered here, by
// message-id name, in one place.
#pragma once

#include <vulkan/vulkan.h>

#include <mutex>
#include <string>
#include <vector>

namespace shaker::render {

class ValidationLog {
 public:
  // Messages at warning severity or above, minus the accepted advisories, in arrival order.
  std::vector<std::string> messages() const;
  void clear();

  // The create-info to chain into VkInstanceCreateInfo and to create the messenger with.
  VkDebugUtilsMessengerCreateInfoEXT messenger_info();

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT types,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                 void* self);
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
};

// True for the message-id names of advisories we accept (see validation.cc for why each is).
bool is_accepted_advisory(const char* message_id_name);

inline constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

}  // namespace shaker::render
