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

struct FoundShader {
  std::shared_ptr<const Program> program;
  std::string path;  // the file it came from
};

// The directory of the compiled standard shaders.
std::string standardShaderDir();

// nullopt when no directory holds the shader. Throws SlError when the file
// found does not compile or is not a valid compiled shader.
std::optional<FoundShader> findShader(const std::string& name, const std::string& searchPath,
                                      const std::string& ribFile);

}  // namespace reyes::sl
