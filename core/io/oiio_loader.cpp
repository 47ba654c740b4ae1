// Finds and loads libreyes_oiio.so (see oiio_module.h).
#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/oiio_module.h"

namespace reyes {
namespace {

constexpr const char* kModuleName = "libreyes_oiio.so";

// Beside the executable (the build tree, or an install that keeps them
// together), else in ../lib/netreyes/ (an install under a prefix).
std::vector<std::filesystem::path> modulePaths() {
  std::error_code ec;
  const auto directory = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return {kModuleName};
  return {directory / kModuleName, directory.parent_path() / "lib" / "netreyes" / kModuleName};
}

OiioModule* load() {
  std::string tried;
  for (const auto& path : modulePaths()) {
    // Lazy: binding every symbol of ~260 libraries up front cost 75 M more instructions.
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
      tried += std::string(tried.empty() ? "" : "; ") + dlerror();
      continue;
    }
    auto* entry = reinterpret_cast<OiioModule* (*)()>(dlsym(handle, "reyesOiioModule"));
    if (!entry) throw std::runtime_error(path.string() + " is not NetReyes's image output module");
    return entry();
  }
  throw std::runtime_error("cannot load the image output module " + std::string(kModuleName) + ": " + tried);
}

std::string notFound(const std::vector<std::filesystem::path>& paths) {
  std::string list;
  for (const auto& path : paths) list += (list.empty() ? "" : ", ") + path.string();
  return "cannot load the image output module " + std::string(kModuleName) + ": none of " + list + " exists";
}

}  // namespace

void checkOiioModuleFound() {
  const auto paths = modulePaths();
  for (const auto& path : paths)
    if (access(path.c_str(), R_OK) == 0) return;
  throw std::runtime_error(notFound(paths));
}

OiioModule& oiioModule() {
  static OiioModule* const module = load();  // a throw leaves it for the next call
  return *module;
}

}  // namespace reyes
