// The validation layer watches a context's whole lifetime: a context created, used and destroyed
// cleanly raises no message at all, and a Vulkan object the code forgets to destroy is reported
// when the device is destroyed — after ~GpuContext, so only a log that outlives the context (as
// the fixture's and `shaker preview --validate`'s do) sees it.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "render/gpu_context.h"

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace shaker::render {
namespace {

GpuOptions lavapipe_with_validation() {
  GpuOptions o;
  o.device = "lavapipe";
  o.validation = true;
  return o;
}

TEST(ValidationLifetime, ACleanContextIsSilentFromCreationToDestruction) {
  std::shared_ptr<const ValidationLog> log;
  {
    GpuContext gpu(lavapipe_with_validation());
    log = gpu.shared_validation_log();
    GpuBuffer b = gpu.create_buffer(256, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    gpu.run_once([&](VkCommandBuffer cmd) { vkCmdFillBuffer(cmd, b.buffer, 0, 256, 7u); });
    gpu.destroy(b);
  }
  ASSERT_NE(log, nullptr);
  EXPECT_EQ(log->messages(), std::vector<std::string>{});
}

TEST(ValidationLifetime, AForgottenBufferIsReportedAtDestruction) {
  std::shared_ptr<const ValidationLog> log;
  size_t before_destruction = 0;
  {
    GpuContext gpu(lavapipe_with_validation());
    log = gpu.shared_validation_log();
    {
#if defined(__SANITIZE_ADDRESS__)
      // LeakSanitizer reports the forgotten buffer at exit as well (render_leak_probe_forgotten
      // holds that it does); here the layer's report is the one under test.
      __lsan::ScopedDisabler leak_expected;
#endif
      GpuBuffer forgotten = gpu.create_buffer(256, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
      (void)forgotten;
    }
    before_destruction = log->messages().size();
  }
  EXPECT_EQ(before_destruction, 0u);
  const std::vector<std::string> m = log->messages();
  ASSERT_FALSE(m.empty());
  bool names_the_buffer = false;
  for (const std::string& s : m) names_the_buffer |= s.find("VkBuffer") != std::string::npos;
  EXPECT_TRUE(names_the_buffer) << m.front();
}

}  // namespace
}  // namespace shaker::render
