#include "render/sanitizer_pins.h"

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>
#endif

namespace shaker::render {

void keep_loaded_libraries_for_sanitizers() {
#if defined(__SANITIZE_ADDRESS__)
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        if (info->dlpi_name && info->dlpi_name[0]) {
          static_cast<std::vector<std::string>*>(out)->emplace_back(info->dlpi_name);
        }
        return 0;
      },
      &names);
  // Outside the iteration, which holds the dynamic linker's lock. The handles are kept: a
  // reference each, so the objects stay (RTLD_NODELETE) past the loader's dlclose.
  for (const std::string& n : names)
    (void)dlopen(n.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace shaker::render
