#pragma once
// Semantic analysis and code generation: a parsed source file to one Program
// per shader it defines.
//
// - Types are checked as RISpec 3.2 chapter 11 has them, with the usual
//   conversions: a float spreads over a triple or a matrix's diagonal, and the
//   triples (color, point, vector, normal) convert into one another.
// - Uniform inference: a variable not declared uniform or varying is uniform
//   until something varying is assigned to it, or it is assigned under varying
//   control flow; code generation then starts over with it varying (until
//   nothing changes). Loops whose break or continue is varying, and functions
//   whose return is, make their bodies varying control flow the same way.
// - User functions are inlined at each call, their parameters bound by
//   reference for `output` ones and by value otherwise; a nested function sees
//   the scope it is called from (what real shaders' `extern` declarations use).
#include <string>
#include <vector>

#include "core/sl/ast.h"
#include "core/sl/bytecode.h"

namespace reyes::sl {

// Throws SlError at the first error.
std::vector<Program> compileSl(const SourceFile& file);

// Preprocesses (core/sl/preprocess.h), lexes, parses and compiles a file.
struct CompileOptions {
  std::vector<std::string> includeDirs;
  std::vector<std::string> defines;  // NAME or NAME=VALUE
};
std::vector<Program> compileSlFile(const std::string& path, const CompileOptions& options = {});

}  // namespace reyes::sl
