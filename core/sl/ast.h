#pragma once
// The syntax tree the parser builds and the compiler walks. Nodes own their
// children; every node keeps the location of its first token.
#include <memory>
#include <string>
#include <vector>

#include "core/sl/types.h"
#include "core/util/fileloc.h"

namespace reyes::sl {

enum class Detail : unsigned char { Default, Uniform, Varying };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum Kind { Number, String, Var, Index, Call, Unary, Binary, Assign, Ternary, Tuple, Cast, ArrayInit } kind;
  FileLoc loc;
  double number = 0;
  std::string text;  // string value, variable or function name, operator, cast space
  Base castTo = Base::Void;
  std::vector<ExprPtr> args;  // operands in order
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
struct Function;

struct Declarator {
  std::string name;
  FileLoc loc;
  int arrayLength = 0;
  ExprPtr init;  // may be null
};

struct Stmt {
  enum Kind { Decl, ExprStmt, If, While, For, Break, Continue, Return, Block, Illuminance, Illuminate, Solar,
              FuncDef, Empty } kind;
  FileLoc loc;
  // Decl
  Detail detail = Detail::Default;
  Type type;
  bool isExtern = false;
  std::vector<Declarator> decls;
  // expressions: ExprStmt (expr), If/While (cond), For (init, cond, step),
  // Return (value), Illuminance/Illuminate/Solar (their arguments)
  std::vector<ExprPtr> exprs;
  std::vector<StmtPtr> body;  // If: then, else; While/For/lighting: the body; Block: statements
  int level = 1;              // Break/Continue
  std::shared_ptr<Function> function;  // FuncDef
};

struct Formal {
  bool output = false;
  Detail detail = Detail::Default;
  Type type;
  std::string name;
  FileLoc loc;
  ExprPtr init;  // shader parameters: the default
};

struct Function {
  std::string name;
  FileLoc loc;
  Type returnType;          // Void for shaders and void functions
  std::string shaderKind;   // "surface", "light", ... for a shader; empty for a function
  std::vector<Formal> params;
  std::vector<StmtPtr> body;
};

struct SourceFile {
  std::vector<std::shared_ptr<Function>> functions;  // in order; shaders among them
};

}  // namespace reyes::sl
