// Finds and loads libreyes_oiio.so (see oiio_module.h).
#include <dlfcn.h>

#include <filesystem>
#include <future>
#include <mutex>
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
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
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

struct Loader {
  std::once_flag started;
  std::shared_future<OiioModule*> module;
};

Loader& loader() {
  static Loader instance;
  return instance;
}

}  // namespace

void startLoadingOiioModule() {
  Loader& l = loader();
  std::call_once(l.started, [&] { l.module = std::async(std::launch::async, load).share(); });
}

OiioModule& oiioModule() {
  startLoadingOiioModule();
  return *loader().module.get();  // rethrows what load() threw
}

}  // namespace reyes
