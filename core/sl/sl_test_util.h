#pragma once
// Compiling Shading Language text in tests: a temporary file per source.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/sl/compiler.h"
#include "core/sl/sl_shader.h"

namespace reyes::sl::testing {

inline std::string tempDir() {
  static const std::string dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("reyes_sl_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

inline std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = tempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

inline std::shared_ptr<const Program> compileText(const std::string& text, const std::string& name = "t.sl") {
  auto programs = compileSlFile(writeFile(name, text));
  return std::make_shared<const Program>(std::move(programs.at(0)));
}

}  // namespace reyes::sl::testing
