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

std::vector<std::string> archiveCandidates(const std::string& includingFile, const std::string& path,
                                           const std::vector<std::string>& searchPath) {
  if (std::filesystem::path(path).is_absolute() || searchPath.empty())
    return {resolveArchivePath(includingFile, path)};
  std::vector<std::string> out;
  for (const std::string& directory : searchPath) {
    const std::string candidate = directory.empty() ? resolveArchivePath(includingFile, path)
                                                    : (std::filesystem::path(directory) / path).lexically_normal().string();
    bool seen = false;
    for (const std::string& c : out) seen = seen || c == candidate;
    if (!seen) out.push_back(candidate);
  }
  return out;
}

std::vector<std::string> expandSearchPath(const std::string& text, const std::vector<std::string>& previous) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(':', start), text.size());
    const std::string entry = text.substr(start, end - start);
    if (entry == "@") {
      out.push_back("");
    } else if (entry == "&") {
      if (previous.empty())
        out.push_back("");
      else
        out.insert(out.end(), previous.begin(), previous.end());
    } else if (!entry.empty()) {
      out.push_back(entry);
    }
    start = end + 1;
  }
  return out;
}

}  // namespace reyes
