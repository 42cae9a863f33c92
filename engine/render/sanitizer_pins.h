// In the sanitizer build (scripts/test.sh --sanitize), keeps every shared object the process has
// loaded mapped until it exits. LeakSanitizer names a leak's frames at exit, by when the Vulkan
// loader (Debian 12's 1.3.239, which predates VK_LOADER_DISABLE_DYNAMIC_LIBRARY_UNLOADING) has
// dlclose'd the driver and the layers: their frames would read '<unknown module>' and no
// suppression (tests/sanitizers/lsan.supp) could tell a driver's own allocation from a Vulkan
// object the project forgot. Elsewhere it does nothing.
#pragma once

namespace shaker::render {

void keep_loaded_libraries_for_sanitizers();

}  // namespace shaker::render
