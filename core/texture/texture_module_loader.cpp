// Finds and loads libreyes_texture.so (see texture_module.h), as
// core/io/image_file_loader.cpp loads the image output modules.
#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/texture/texture_module.h"

namespace reyes {

namespace {

constexpr const char* kModuleFile = "libreyes_texture.so";

// Beside the executable, else in ../lib/netreyes/.
std::vector<std::filesystem::path> modulePaths() {
  std::error_code ec;
  const auto directory = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return {kModuleFile};
  return {directory / kModuleFile, directory.parent_path() / "lib" / "netreyes" / kModuleFile};
}

TextureModule* load() {
  std::string tried;
  for (const auto& path : modulePaths()) {
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
      tried += std::string(tried.empty() ? "" : "; ") + dlerror();
      continue;
    }
    auto* entry = reinterpret_cast<TextureModule* (*)()>(dlsym(handle, "reyesTextureModule"));
    if (!entry) throw std::runtime_error(path.string() + " is not NetReyes's texture module");
    return entry();
  }
  throw std::runtime_error(std::string("cannot load the texture module ") + kModuleFile + ": " + tried);
}

}  // namespace

TextureModule& textureModule() {
  static std::mutex mutex;
  static TextureModule* module = nullptr;
  std::lock_guard lock(mutex);
  if (!module) module = load();  // a throw leaves it for the next call
  return *module;
}

}  // namespace reyes
