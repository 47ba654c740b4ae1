#pragma once
// Finding a shader by name, as `Surface "name"` and `LightSource "name"` ask:
// on the shader search path (Option "searchpath" "shader", directories
// separated by ':'; "&" is the previous path, "@" the standard library), by
// default the RIB file's directory and then the standard library. In each
// directory name.slb is read, or name.sl compiled on the fly.
#include <memory>
#include <optional>
#include <string>

#include "core/sl/bytecode.h"

namespace reyes::sl {

// Where shaders are read from. The default is the local disk; the farm's
// dispatcher records what it reads and compiles so that the servers get the
// same compiled bytes, and a server reads only what was shipped.
class ShaderFiles {
 public:
  virtual ~ShaderFiles() = default;
  // The bytes of the compiled shader at `path` (a .slb), or nullopt.
  virtual std::optional<std::string> readCompiled(const std::string& path) = 0;
  // Whether a .sl on the local disk may be compiled on the fly.
  virtual bool mayCompile() const { return true; }
  // A shader compiled on the fly, as the .slb bytes at slbPath.
  virtual void compiled(const std::string& slbPath, const std::string& bytes) {}
};

// The local disk.
class LocalShaderFiles : public ShaderFiles {
 public:
  std::optional<std::string> readCompiled(const std::string& path) override;
};

struct FoundShader {
  std::shared_ptr<const Program> program;
  std::string path;       // the file it came from
  bool standard = false;  // one of the standard library built into the program (set by its finder)
};

// The directory of the compiled standard shaders.
std::string standardShaderDir();

// nullopt when no directory holds the shader. Throws SlError when the file
// found does not compile or is not a valid compiled shader.
std::optional<FoundShader> findShader(const std::string& name, const std::string& searchPath,
                                      const std::string& ribFile, ShaderFiles* files = nullptr);

}  // namespace reyes::sl
