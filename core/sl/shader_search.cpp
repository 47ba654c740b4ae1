#include "core/sl/shader_search.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/sl/compiler.h"
#include "core/sl/error.h"

#ifndef NETREYES_STANDARD_SHADER_DIR
#define NETREYES_STANDARD_SHADER_DIR "shaders"
#endif

namespace reyes::sl {

namespace {

std::vector<std::string> directories(const std::string& searchPath, const std::string& ribFile) {
  const std::string ribDir =
      ribFile.empty() || ribFile == "-" ? "." : std::filesystem::path(ribFile).parent_path().string();
  const std::string defaults = (ribDir.empty() ? "." : ribDir) + ":@";
  std::string path = searchPath.empty() ? defaults : searchPath;
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= path.size()) {
    size_t colon = path.find(':', start);
    if (colon == std::string::npos) colon = path.size();
    std::string dir = path.substr(start, colon - start);
    if (dir == "&") {
      for (auto& d : directories("", ribFile)) out.push_back(d);
    } else if (dir == "@") {
      out.push_back(standardShaderDir());
    } else if (!dir.empty()) {
      if (std::filesystem::path(dir).is_relative() && !ribDir.empty()) dir = (std::filesystem::path(ribDir) / dir).string();
      out.push_back(dir);
    }
    start = colon + 1;
  }
  return out;
}

FileLoc fileLoc(const std::string& path) {
  FileLoc l;
  l.file = std::make_shared<const std::string>(path);
  return l;
}

}  // namespace

std::string standardShaderDir() { return NETREYES_STANDARD_SHADER_DIR; }

std::optional<std::string> LocalShaderFiles::readCompiled(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::optional<FoundShader> findShader(const std::string& name, const std::string& searchPath,
                                      const std::string& ribFile, ShaderFiles* files) {
  namespace fs = std::filesystem;
  LocalShaderFiles local;
  if (!files) files = &local;
  // A name no file can have (empty, longer than a path may be, or with a NUL)
  // is not looked for: a hostile 50 MB name must stay cheap.
  constexpr size_t kMaxPath = 4096;
  if (name.empty() || name.size() > kMaxPath || name.find('\0') != std::string::npos) return std::nullopt;
  std::vector<std::string> dirs = fs::path(name).is_absolute() ? std::vector<std::string>{""} : directories(searchPath, ribFile);
  for (const std::string& dir : dirs) {
    const fs::path base = dir.empty() ? fs::path(name) : fs::path(dir) / name;
    const std::string compiled = base.string() + kBytecodeExtension;
    const std::string source = base.string() + ".sl";
    std::error_code ec;
    if (auto bytes = files->readCompiled(compiled)) {
      std::string error;
      auto program = readProgram(*bytes, &error);
      if (!program) throw SlError(fileLoc(compiled), error);
      return FoundShader{std::make_shared<const Program>(std::move(*program)), compiled};
    }
    if (files->mayCompile() && fs::is_regular_file(source, ec)) {
      CompileOptions options;
      options.includeDirs = {fs::path(source).parent_path().string()};
      auto programs = compileSlFile(source, options);
      const std::string wanted = fs::path(name).filename().string();
      for (auto& p : programs)
        if (p.name == wanted) {
          files->compiled(compiled, writeProgram(p));
          return FoundShader{std::make_shared<const Program>(std::move(p)), source};
        }
      throw SlError(fileLoc(source), "the file defines no shader named \"" + wanted + "\"");
    }
  }
  return std::nullopt;
}

}  // namespace reyes::sl
