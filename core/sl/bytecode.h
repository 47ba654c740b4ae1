#pragma once
// The compiled form of a shader: the contract between reyes-slc and the
// renderer's interpreter, and the versioned file format both read (.slb).
//
// A program is a table of registers and a list of instructions. A register
// holds one value of its type: uniform registers one per grid, varying ones one
// per vertex (structure of arrays: component c of vertex i at c * n + i).
// Control flow is structured: If, Loop, Block (an inlined function, so that
// `return` can leave it), Illuminance, Illuminate and Solar hold the indices
// where their parts end, and the interpreter runs each part with its own run
// flags.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/sl/types.h"

namespace reyes::sl {

// Bump when the meaning or layout of anything below changes.
inline constexpr uint32_t kBytecodeVersion = 2;  // 2: texture calls take a channel
inline constexpr char kBytecodeMagic[4] = {'R', 'S', 'L', 'B'};
inline constexpr const char* kBytecodeExtension = ".slb";

enum class Op : uint16_t {
  Mov,        // dst = a (a float is spread over a triple's components)
  Add, Sub, Mul, Div,  // component-wise, a float operand spread over the other's components
  Neg,        // dst = -a
  Not,        // dst = !a
  Lt, Le, Gt, Ge, Eq, Ne,  // dst (float) = a op b; Eq/Ne compare every component
  And, Or,    // dst (float) = a && b, a || b
  Dot,        // dst = a . b
  Cross,      // dst = a ^ b
  MatMul,     // dst = a * b (matrices)
  FloatToMatrix,  // dst = a * identity
  MakeTuple,  // dst = (args[0], args[1], ...): 3 or 16 floats
  ArrayGet,   // dst = a[b]
  ArraySet,   // a[b] = c
  Select,     // dst = a ? b : c
  Call,       // dst = builtin `callee`(args...); dst may be -1
  If,         // a: condition; then = [pc+1, jump[0]), else = [jump[0], jump[1])
  Loop,       // condition code [pc+1, jump[0]) leaves its value in a; body [jump[0], jump[1]); step [jump[1], jump[2])
  Break,      // a: level
  Continue,   // a: level
  Block,      // body [pc+1, jump[0]); `Return` leaves it
  Return,
  Illuminance,  // a: P, b: axis (-1: none), c: angle, args[0]: category (-1: none); body [pc+1, jump[0])
  Illuminate,   // a: from, b: axis (-1: none), c: angle; body [pc+1, jump[0])
  Solar,        // b: axis (-1: none), c: angle; body [pc+1, jump[0])
  Count
};

const char* opName(Op op);

struct Instruction {
  Op op = Op::Mov;
  int32_t dst = -1, a = -1, b = -1, c = -1;
  int32_t jump[3] = {0, 0, 0};
  int32_t callee = -1;  // Call: index into Program::callees
  std::vector<int32_t> args;
  // Where the source was, for run-time reports.
  int32_t file = -1, line = 0, column = 0;
};

enum class RegKind : uint8_t { Temp, Local, Constant, Param, Global };

struct Register {
  Type type;
  bool varying = false;
  RegKind kind = RegKind::Temp;
  std::string name;                  // params, globals, locals
  std::vector<float> constant;       // Constant: the value (components x array length)
  std::vector<std::string> strings;  // Constant strings
  int components() const { return type.components(); }
  int elements() const { return type.isArray() ? type.arrayLength : 1; }
};

struct ParamInfo {
  int32_t reg = -1;
  bool output = false;
  // The default's code: [initBegin, initEnd), run when the scene does not set
  // the parameter.
  int32_t initBegin = 0, initEnd = 0;
  // The default as computed at compile time (--info), if it is a constant.
  std::vector<float> defaultValue;
  std::vector<std::string> defaultStrings;
  std::string defaultSpace;  // "shader" for point "shader" (0,0,0) and the like
};

struct GlobalUse {
  std::string name;
  int32_t reg = -1;
  bool written = false;
};

struct Program {
  std::string name;
  std::string kind;  // surface, light, displacement, volume, imager
  std::vector<std::string> files;  // source files named by Instruction::file
  std::vector<Register> regs;
  std::vector<ParamInfo> params;
  std::vector<GlobalUse> globals;
  std::vector<std::string> callees;  // builtin signatures, e.g. "sin(f)"
  std::vector<Instruction> code;
  int32_t mainBegin = 0;  // [mainBegin, code.size()): the body; before it, the defaults
  // Oi = Os is the only assignment to Oi, unconditional (lets the renderer
  // know a grid's opacity before shading).
  bool opacityIsOs = false;
  // A light with no illuminate or solar: ambient.
  bool isAmbientLight = false;
};

std::string writeProgram(const Program& program);
// nullopt with a reason in *error for a file that is not a valid program of
// this version (never crashes on bad bytes).
std::optional<Program> readProgram(const std::string& bytes, std::string* error);

// What `reyes-slc --info` prints: the shader's kind, name, and parameters with
// their types and defaults.
std::string describeProgram(const Program& program);

}  // namespace reyes::sl
