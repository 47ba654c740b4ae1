// The .slb file: magic "RSLB", version, then the program's tables in order.
// Little-endian 32-bit integers and floats; strings are a length and bytes.
// The reader checks every count and index, so a damaged file is refused.
#include <cstring>
#include <sstream>

#include "core/sl/bytecode.h"

namespace reyes::sl {

const char* opName(Op op) {
  static const char* names[] = {"mov", "add", "sub", "mul", "div", "neg", "not", "lt", "le", "gt", "ge", "eq", "ne",
                                "and", "or", "dot", "cross", "matmul", "ftomatrix", "tuple", "aget", "aset",
                                "select", "call", "if", "loop", "break", "continue", "block", "return",
                                "illuminance", "illuminate", "solar"};
  static_assert(sizeof(names) / sizeof(names[0]) == size_t(Op::Count));
  return size_t(op) < size_t(Op::Count) ? names[size_t(op)] : "?";
}

namespace {

class Writer {
 public:
  std::string out;
  void u32(uint32_t v) {
    char b[4];
    for (int i = 0; i < 4; ++i) b[i] = char((v >> (8 * i)) & 0xff);
    out.append(b, 4);
  }
  void i32(int32_t v) { u32(uint32_t(v)); }
  void f32(float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    u32(v);
  }
  void str(const std::string& s) {
    u32(uint32_t(s.size()));
    out += s;
  }
  void floats(const std::vector<float>& v) {
    u32(uint32_t(v.size()));
    for (float f : v) f32(f);
  }
  void strings(const std::vector<std::string>& v) {
    u32(uint32_t(v.size()));
    for (auto& s : v) str(s);
  }
};

struct Bad {
  std::string why;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  uint32_t u32() {
    if (p_ + 4 > s_.size()) throw Bad{"truncated"};
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t((unsigned char)s_[p_ + i]) << (8 * i);
    p_ += 4;
    return v;
  }
  int32_t i32() { return int32_t(u32()); }
  float f32() {
    uint32_t v = u32();
    float f;
    std::memcpy(&f, &v, 4);
    return f;
  }
  uint32_t count(size_t minBytesEach) {
    uint32_t n = u32();
    if (minBytesEach && n > (s_.size() - p_) / minBytesEach) throw Bad{"a count runs past the end of the file"};
    return n;
  }
  std::string str() {
    uint32_t n = count(1);
    std::string r = s_.substr(p_, n);
    p_ += n;
    return r;
  }
  std::vector<float> floats() {
    std::vector<float> v(count(4));
    for (auto& f : v) f = f32();
    return v;
  }
  std::vector<std::string> strings() {
    std::vector<std::string> v(count(4));
    for (auto& x : v) x = str();
    return v;
  }
  bool atEnd() const { return p_ == s_.size(); }

 private:
  const std::string& s_;
  size_t p_ = 0;
};

}  // namespace

std::string writeProgram(const Program& p) {
  Writer w;
  w.out.append(kBytecodeMagic, 4);
  w.u32(kBytecodeVersion);
  w.str(p.name);
  w.str(p.kind);
  w.strings(p.files);
  w.u32(uint32_t(p.regs.size()));
  for (auto& r : p.regs) {
    w.u32(uint32_t(r.type.base));
    w.i32(r.type.arrayLength);
    w.u32(r.varying);
    w.u32(uint32_t(r.kind));
    w.str(r.name);
    w.floats(r.constant);
    w.strings(r.strings);
  }
  w.u32(uint32_t(p.params.size()));
  for (auto& pa : p.params) {
    w.i32(pa.reg);
    w.u32(pa.output);
    w.i32(pa.initBegin);
    w.i32(pa.initEnd);
    w.floats(pa.defaultValue);
    w.strings(pa.defaultStrings);
    w.str(pa.defaultSpace);
  }
  w.u32(uint32_t(p.globals.size()));
  for (auto& g : p.globals) {
    w.str(g.name);
    w.i32(g.reg);
    w.u32(g.written);
  }
  w.strings(p.callees);
  w.u32(uint32_t(p.code.size()));
  for (auto& in : p.code) {
    w.u32(uint32_t(in.op));
    w.i32(in.dst);
    w.i32(in.a);
    w.i32(in.b);
    w.i32(in.c);
    for (int j = 0; j < 3; ++j) w.i32(in.jump[j]);
    w.i32(in.callee);
    w.u32(uint32_t(in.args.size()));
    for (int32_t a : in.args) w.i32(a);
    w.i32(in.file);
    w.i32(in.line);
    w.i32(in.column);
  }
  w.i32(p.mainBegin);
  w.u32(p.opacityIsOs);
  w.u32(p.isAmbientLight);
  return w.out;
}

std::optional<Program> readProgram(const std::string& bytes, std::string* error) {
  auto failWith = [&](const std::string& why) -> std::optional<Program> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kBytecodeMagic, 4) != 0)
    return failWith("not a compiled shader (no RSLB header)");
  try {
    Reader r(bytes);
    r.u32();
    const uint32_t version = r.u32();
    if (version != kBytecodeVersion)
      return failWith("compiled for byte-code version " + std::to_string(version) + ", this renderer reads " +
                      std::to_string(kBytecodeVersion) + "; recompile it with reyes-slc");
    Program p;
    p.name = r.str();
    p.kind = r.str();
    p.files = r.strings();
    p.regs.resize(r.count(28));
    for (auto& reg : p.regs) {
      uint32_t base = r.u32();
      if (base > uint32_t(Base::String)) throw Bad{"a register has an unknown type"};
      reg.type.base = Base(base);
      reg.type.arrayLength = r.i32();
      if (reg.type.arrayLength < 0 || reg.type.arrayLength > (1 << 20)) throw Bad{"a bad array length"};
      reg.varying = r.u32() != 0;
      uint32_t kind = r.u32();
      if (kind > uint32_t(RegKind::Global)) throw Bad{"a register has an unknown kind"};
      reg.kind = RegKind(kind);
      reg.name = r.str();
      reg.constant = r.floats();
      reg.strings = r.strings();
      if (reg.kind == RegKind::Constant && reg.type.base != Base::String &&
          reg.constant.size() != size_t(reg.components() * reg.elements()))
        throw Bad{"a constant has the wrong size"};
    }
    const int32_t nregs = int32_t(p.regs.size());
    auto checkReg = [&](int32_t i, bool optional) {
      if ((optional && i == -1) || (i >= 0 && i < nregs)) return;
      throw Bad{"an instruction names a register that does not exist"};
    };
    p.params.resize(r.count(24));
    for (auto& pa : p.params) {
      pa.reg = r.i32();
      checkReg(pa.reg, false);
      pa.output = r.u32() != 0;
      pa.initBegin = r.i32();
      pa.initEnd = r.i32();
      pa.defaultValue = r.floats();
      pa.defaultStrings = r.strings();
      pa.defaultSpace = r.str();
    }
    p.globals.resize(r.count(12));
    for (auto& g : p.globals) {
      g.name = r.str();
      g.reg = r.i32();
      checkReg(g.reg, false);
      g.written = r.u32() != 0;
    }
    p.callees = r.strings();
    p.code.resize(r.count(48));
    for (auto& in : p.code) {
      uint32_t op = r.u32();
      if (op >= uint32_t(Op::Count)) throw Bad{"an unknown instruction"};
      in.op = Op(op);
      in.dst = r.i32();
      in.a = r.i32();
      in.b = r.i32();
      in.c = r.i32();
      for (int j = 0; j < 3; ++j) in.jump[j] = r.i32();
      in.callee = r.i32();
      in.args.resize(r.count(4));
      for (auto& a : in.args) a = r.i32();
      in.file = r.i32();
      in.line = r.i32();
      in.column = r.i32();
    }
    p.mainBegin = r.i32();
    p.opacityIsOs = r.u32() != 0;
    p.isAmbientLight = r.u32() != 0;
    if (!r.atEnd()) throw Bad{"bytes after the end of the program"};
    // Every index must lie inside its table, and every jump inside the code
    // and after its instruction, so the interpreter never leaves the program.
    const int32_t ncode = int32_t(p.code.size());
    if (p.mainBegin < 0 || p.mainBegin > ncode) throw Bad{"a bad entry point"};
    for (auto& pa : p.params)
      if (pa.initBegin < 0 || pa.initEnd < pa.initBegin || pa.initEnd > p.mainBegin) throw Bad{"a bad default"};
    for (int32_t pc = 0; pc < ncode; ++pc) {
      const Instruction& in = p.code[pc];
      const bool control = in.op == Op::Break || in.op == Op::Continue;
      if (!control) {
        checkReg(in.dst, true);
        checkReg(in.a, true);
      }
      checkReg(in.b, true);
      checkReg(in.c, true);
      for (int32_t a : in.args) checkReg(a, true);
      if (in.op == Op::Call && (in.callee < 0 || in.callee >= int32_t(p.callees.size())))
        throw Bad{"a call names no function"};
      if (in.file < -1 || in.file >= int32_t(p.files.size())) throw Bad{"a bad source file index"};
      int jumps = 0;
      switch (in.op) {
        case Op::If: jumps = 2; break;
        case Op::Loop: jumps = 3; break;
        case Op::Block: case Op::Illuminance: case Op::Illuminate: case Op::Solar: jumps = 1; break;
        default: break;
      }
      int32_t prev = pc + 1;
      for (int j = 0; j < jumps; ++j) {
        if (in.jump[j] < prev || in.jump[j] > ncode) throw Bad{"a jump leaves the program"};
        prev = in.jump[j];
      }
      if ((in.op == Op::If || in.op == Op::Select) && in.a < 0) throw Bad{"a condition is missing"};
      if (in.op == Op::Loop && in.a < 0) throw Bad{"a loop has no condition"};
    }
    return p;
  } catch (const Bad& b) {
    return failWith("damaged compiled shader: " + b.why);
  }
}

namespace {

std::string formatValue(const Register& r, const ParamInfo& pa) {
  std::ostringstream s;
  if (r.type.base == Base::String) {
    s << "{";
    for (size_t i = 0; i < pa.defaultStrings.size(); ++i) s << (i ? ", " : "") << "\"" << pa.defaultStrings[i] << "\"";
    s << "}";
    std::string t = s.str();
    return pa.defaultStrings.size() == 1 ? "\"" + pa.defaultStrings[0] + "\"" : t;
  }
  if (pa.defaultValue.empty()) return "(computed)";
  if (!pa.defaultSpace.empty()) s << "\"" << pa.defaultSpace << "\" ";
  const bool group = pa.defaultValue.size() > 1;
  if (group) s << "[";
  for (size_t i = 0; i < pa.defaultValue.size(); ++i) s << (i ? " " : "") << pa.defaultValue[i];
  if (group) s << "]";
  return s.str();
}

}  // namespace

std::string describeProgram(const Program& p) {
  std::ostringstream s;
  s << p.kind << " \"" << p.name << "\"\n";
  for (auto& pa : p.params) {
    const Register& r = p.regs[size_t(pa.reg)];
    s << "    \"" << r.name << "\" \"" << (pa.output ? "output " : "") << (r.varying ? "varying " : "uniform ")
      << typeName(r.type) << "\"\n";
    s << "\t\tDefault value: " << formatValue(r, pa) << "\n";
  }
  return s.str();
}

}  // namespace reyes::sl
