#pragma once
// Where the parser reads RIB files and ReadArchive archives from. A render
// server gives the parser a FileSystem that serves only the files shipped with
// the scene; the command-line renderer uses the local disk.
#include <optional>
#include <string>
#include <vector>

namespace reyes {

class FileSystem {
 public:
  virtual ~FileSystem() = default;
  // The whole contents of `path`, or nullopt if it cannot be read.
  virtual std::optional<std::string> read(const std::string& path) = 0;
};

class LocalFileSystem : public FileSystem {
 public:
  std::optional<std::string> read(const std::string& path) override;
};

// The path ReadArchive `path` names when written in `includingFile`: relative
// paths are taken from the including file's directory, absolute ones as is.
std::string resolveArchivePath(const std::string& includingFile, const std::string& path);

// The paths an archive `path` written in `includingFile` may be, in the
// order to try them: an absolute path as is; a relative one in each
// directory of `searchPath` ("" standing for the including file's directory,
// others taken as written, relative to the working directory as RenderMan
// takes them); with no search path, the including file's directory alone.
std::vector<std::string> archiveCandidates(const std::string& includingFile, const std::string& path,
                                           const std::vector<std::string>& searchPath);

// Option "searchpath" text: directories separated by ':', in which "@" is the
// default (the including file's directory, written "") and "&" the previous
// search path (`previous`; empty means the default).
std::vector<std::string> expandSearchPath(const std::string& text, const std::vector<std::string>& previous);

}  // namespace reyes
