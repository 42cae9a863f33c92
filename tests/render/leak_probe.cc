// `render_leak_probe forget|destroy`: a lavapipe context under the validation layer that makes a
// buffer and, with `forget`, never destroys it — the test-only path of a Vulkan object the
// project forgets. It prints every validation message from the context's creation to its
// destruction and exits 1 when there was one. The CTest entries (CMakeLists.txt) hold that the
// forgotten buffer is reported by the layer's object tracking at destruction and, in the
// sanitizer build, by LeakSanitizer too (its suppressions, tests/sanitizers/lsan.supp, must not
// cover it), and that the run which destroys it is clean under both.
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/gpu_context.h"

int main(int argc, char** argv) {
  using namespace shaker::render;
  const bool forget = argc == 2 && std::strcmp(argv[1], "forget") == 0;
  if (argc != 2 || (!forget && std::strcmp(argv[1], "destroy") != 0)) {
    std::fprintf(stderr, "usage: render_leak_probe forget|destroy\n");
    return 2;
  }
  std::shared_ptr<const ValidationLog> log;
  try {
    GpuOptions o;
    o.device = "lavapipe";
    o.validation = true;
    GpuContext gpu(o);
    log = gpu.shared_validation_log();
    GpuBuffer b = gpu.create_buffer(4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!forget) gpu.destroy(b);
  } catch (const shaker::Error& e) {
    std::fprintf(stderr, "render_leak_probe: %s\n", e.what());
    return 2;
  }
  const std::vector<std::string> messages = log->messages();
  for (const std::string& m : messages) std::printf("validation: %s\n", m.c_str());
  std::fflush(stdout);
  return messages.empty() ? 0 : 1;
}
