// reyes-slc: compiles RenderMan Shading Language source to byte-code.
//
//   reyes-slc [-I DIR] [-D NAME[=VAL]] [-o FILE] shader.sl...
//   reyes-slc --info shader.slb...
//
// Each shader a file defines is written to <shadername>.slb (in the current
// directory, or FILE with -o when there is one shader). A file with an error
// writes nothing; the exit status is 1 if any file failed.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/sl/bytecode.h"
#include "core/sl/compiler.h"
#include "core/sl/error.h"

namespace {

bool writeAtomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out.write(bytes.data(), std::streamsize(bytes.size()))) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"reyes-slc: the RenderMan Shading Language compiler"};
  std::vector<std::string> includes, defines, inputs;
  std::string output;
  bool info = false;
  app.add_option("-I", includes, "add a directory to the #include search path");
  app.add_option("-D", defines, "define a preprocessor macro (NAME or NAME=VALUE)");
  app.add_option("-o", output, "the output file (one shader only)");
  app.add_flag("--info", info, "print the type, parameters and defaults of compiled shaders");
  app.add_option("files", inputs, "shader sources (.sl), or compiled shaders with --info")->required();
  CLI11_PARSE(app, argc, argv);

  int status = 0;
  if (info) {
    for (auto& path : inputs) {
      std::ifstream in(path, std::ios::binary);
      std::stringstream buf;
      buf << in.rdbuf();
      std::string error;
      auto prog = in ? reyes::sl::readProgram(buf.str(), &error) : std::nullopt;
      if (!in) error = "cannot read the file";
      if (!prog) {
        std::cerr << path << ": error: " << error << "\n";
        status = 1;
        continue;
      }
      std::cout << reyes::sl::describeProgram(*prog);
    }
    return status;
  }
  if (!output.empty() && inputs.size() > 1) {
    std::cerr << "reyes-slc: error: -o names one output, but " << inputs.size() << " files are given\n";
    return 2;
  }
  for (auto& path : inputs) {
    try {
      reyes::sl::CompileOptions options;
      options.includeDirs = includes;
      options.defines = defines;
      const auto programs = reyes::sl::compileSlFile(path, options);
      if (!output.empty() && programs.size() > 1) {
        std::cerr << path << ": error: -o names one output, but the file defines " << programs.size() << " shaders\n";
        status = 1;
        continue;
      }
      for (auto& p : programs) {
        const std::string out = output.empty() ? p.name + reyes::sl::kBytecodeExtension : output;
        if (!writeAtomically(out, reyes::sl::writeProgram(p))) {
          std::cerr << out << ": error: cannot write the file\n";
          status = 1;
        }
      }
    } catch (const reyes::sl::SlError& e) {
      std::cerr << e.what() << "\n";
      status = 1;
    }
  }
  return status;
}
