#include "core/rib/filesystem.h"

#include <filesystem>
#include <fstream>

namespace reyes {

std::optional<std::string> LocalFileSystem::read(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) return std::nullopt;
  // One buffer of the file's size: a 60 MB scene read through a growing
  // stream would be copied as it doubles, and briefly held twice.
  std::string contents(size_t(size), '\0');
  in.read(contents.data(), std::streamsize(size));
  if (in.bad()) return std::nullopt;
  contents.resize(size_t(in.gcount()));  // the file may have shrunk meanwhile
  return contents;
}

std::string resolveArchivePath(const std::string& includingFile, const std::string& path) {
  std::filesystem::path archive(path);
  if (archive.is_absolute()) return archive.lexically_normal().string();
  std::filesystem::path directory = std::filesystem::path(includingFile).parent_path();
  return (directory / archive).lexically_normal().string();
}

}  // namespace reyes
