// Finds and loads the image file modules (see image_file_module.h).
#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/image_file_module.h"

namespace reyes {
namespace {

// Beside the executable (the build tree, or an install that keeps them
// together), else in ../lib/netreyes/ (an install under a prefix).
std::vector<std::filesystem::path> modulePaths(const char* moduleFile) {
  std::error_code ec;
  const auto directory = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) return {moduleFile};
  return {directory / moduleFile, directory.parent_path() / "lib" / "netreyes" / moduleFile};
}

std::string cannotLoad(const char* moduleFile) {
  return "cannot load the image output module " + std::string(moduleFile) + ": ";
}

ImageFileModule* load(const char* moduleFile) {
  std::string tried;
  for (const auto& path : modulePaths(moduleFile)) {
    // Lazy: binding every symbol of OpenImageIO's ~260 libraries up front cost 75 M more instructions.
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
      tried += std::string(tried.empty() ? "" : "; ") + dlerror();
      continue;
    }
    auto* entry = reinterpret_cast<ImageFileModule* (*)()>(dlsym(handle, "reyesImageFileModule"));
    if (!entry) throw std::runtime_error(path.string() + " is not one of NetReyes's image output modules");
    return entry();
  }
  throw std::runtime_error(cannotLoad(moduleFile) + tried);
}

}  // namespace

const char* imageFileModuleFor(ImageFormat format, const std::string& compression) {
  switch (format) {
    case ImageFormat::OpenEXR: {
      // OpenEXR's C library (3.1) has no DWA coder: OpenImageIO's C++ OpenEXR does it.
      std::string method = compression.substr(0, compression.find(':'));
      for (char& c : method) c = char(std::tolower(static_cast<unsigned char>(c)));
      return method == "dwaa" || method == "dwab" ? "libreyes_oiio.so" : "libreyes_exr.so";
    }
    case ImageFormat::TIFF: {
      // libtiff's JPEG and fax coders: left to OpenImageIO, which sets them up.
      const std::string method = compression.substr(0, compression.find(':'));
      return method == "jpeg" || method == "ccittrle" ? "libreyes_oiio.so" : "libreyes_tiff.so";
    }
    case ImageFormat::PNG:
      return "libreyes_png.so";
    case ImageFormat::JPEG:
      return "libreyes_oiio.so";
  }
  return "libreyes_oiio.so";
}

void checkImageFileModuleFound(const char* moduleFile) {
  const auto paths = modulePaths(moduleFile);
  std::string list;
  for (const auto& path : paths) {
    if (access(path.c_str(), R_OK) == 0) return;
    list += (list.empty() ? "" : ", ") + path.string();
  }
  throw std::runtime_error(cannotLoad(moduleFile) + "none of " + list + " exists");
}

ImageFileModule& imageFileModule(const char* moduleFile) {
  static std::mutex mutex;
  static std::map<std::string, ImageFileModule*> loaded;
  std::lock_guard lock(mutex);
  ImageFileModule*& module = loaded[moduleFile];
  if (!module) module = load(moduleFile);  // a throw leaves it for the next call
  return *module;
}

}  // namespace reyes
