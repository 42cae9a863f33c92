#include "render/validation.h"

#include <cstring>

namespace shaker::render {

namespace {

// Advisories that are not defects of ours. Keep each with its reason.
constexpr const char* kAcceptedAdvisories[] = {
    // The loader's note that a layer manifest points at an older API version than the driver.
    "Loader Message",
    // Best practices (the CI run of tests/render/CMakeLists.txt enables them), each reviewed:
    // VK_EXT_debug_utils is a debugging extension: it is enabled only when validating, which
    // is what it is for.
    "UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
    // The renderer and the viewer each re-record one long-lived command buffer per frame and
    // reset it alone (vkResetCommandBuffer), which needs the pool's per-buffer reset flag.
    "UNASSIGNED-BestPractices-vkCreateCommandPool-command-buffer-reset",
    // A renderer makes about a dozen buffers and images once, each with its own allocation; far
    // below any allocation-count limit, and a sub-allocator would buy nothing on host memory.
    "UNASSIGNED-BestPractices-vkAllocateMemory-small-allocation",
    "UNASSIGNED-BestPractices-vkBindMemory-small-dedicated-allocation",
    // The shadow map's first transition discards its contents: frames without shadows bind it
    // unwritten, but their light projection sends every point onto the sampler's lit border, so
    // its texels are never read (renderer.cc).
    "UNASSIGNED-BestPractices-TransitionUndefinedToReadOnly",
};

}  // namespace

bool is_accepted_advisory(const char* name) {
  if (name == nullptr) return false;
  for (const char* a : kAcceptedAdvisories) {
    if (std::strcmp(a, name) == 0) return true;
  }
  return false;
}

std::vector<std::string> ValidationLog::messages() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return messages_;
}

void ValidationLog::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  messages_.clear();
}

VkDebugUtilsMessengerCreateInfoEXT ValidationLog::messenger_info() {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &ValidationLog::callback;
  info.pUserData = this;
  return info;
}

VKAPI_ATTR VkBool32 VKAPI_CALL ValidationLog::callback(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* self) {
  if (is_accepted_advisory(data->pMessageIdName)) return VK_FALSE;
  auto* log = static_cast<ValidationLog*>(self);
  std::string m =
      (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error: " : "warning: ";
  if (data->pMessageIdName) m += std::string("[") + data->pMessageIdName + "] ";
  if (data->pMessage) m += data->pMessage;
  std::lock_guard<std::mutex> lock(log->mutex_);
  log->messages_.push_back(std::move(m));
  return VK_FALSE;
}

}  // namespace shaker::render
