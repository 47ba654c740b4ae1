#pragma once
// The interpreter: runs a Program over a grid of n vertices, breadth first.
// Each instruction runs over every vertex whose run flag is set; uniform
// registers hold one value computed once per grid; If/Loop/Block/lighting
// statements run their parts with run flags of their own, and a part whose
// run flags are all off is skipped.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/sl/bytecode.h"

namespace reyes {
class ShadingContext;
class ShadingGrid;
class LightShader;
class TextureContext;
}  // namespace reyes

namespace reyes::sl {

using Mask = std::vector<uint8_t>;

// What a shader sees besides its registers.
struct Environment {
  ShadingContext* shading = nullptr;  // surfaces: the lights; null for lights
  const ShadingGrid* grid = nullptr;
  glm::dmat4 cameraFromShader{1.0};
  glm::dmat4 cameraFromWorld{1.0};
  // texture(), environment(), shadow() and textureinfo() read through it;
  // null: every lookup is an error.
  TextureContext* textures = nullptr;
  double nearClip = 1e-10, farClip = 1e30;  // Clipping, for depth()
  // camera-from-space for a named coordinate system; false if unknown.
  std::function<bool(const std::string&, glm::dmat4&)> namedSpace;
  // Runs for the first run-time error of this grid (the interpreter goes on).
  std::function<void(const Instruction&, const std::string&)> report;
  // printf()'s output, one call per line printed; null: discarded.
  std::function<void(const std::string&)> print;
};

// A light's results while a surface's illuminance loop runs.
struct LightSample {
  const std::vector<glm::vec3>* L = nullptr;  // surface point to light
  const std::vector<glm::vec3>* Cl = nullptr;
};

class Machine {
 public:
  Machine(const Program& program, size_t n, Environment env);

  const Program& program() const { return prog_; }
  size_t size() const { return n_; }
  Environment& env() { return env_; }

  // Component c of element e of register r: vertex i at ptr(r, e, c)[i * vstep(r)].
  float* ptr(int32_t r, int e = 0, int c = 0) {
    const Register& R = prog_.regs[size_t(r)];
    const size_t per = R.varying ? n_ : 1;
    return data_[size_t(r)].data() + (size_t(e) * size_t(R.components()) + size_t(c)) * per;
  }
  size_t vstep(int32_t r) const { return prog_.regs[size_t(r)].varying ? 1 : 0; }
  std::string& str(int32_t r, int e = 0) { return strings_[size_t(r)][size_t(e)]; }

  // Copies a value of the register's type into every vertex (the whole register).
  void fill(int32_t r, const std::vector<float>& value);
  // Runs the default of one parameter, or the body, with run flags m.
  void run(int32_t begin, int32_t end, Mask& m);

  void fail(const Instruction& in, const std::string& message);

  // The loop variables of illuminance, for the built-in lighting functions:
  // the current light's L and Cl (null outside illuminance).
  int32_t regL = -1, regCl = -1;

 private:
  struct Frame {
    bool isBlock = false;  // an inlined function, or the shader's body
    Mask brk, cont;
  };
  const Program& prog_;
  size_t n_;
  Environment env_;
  std::vector<std::vector<float>> data_;
  std::vector<std::vector<std::string>> strings_;
  std::vector<Frame> frames_;
  bool failed_ = false;

  void exec(int32_t begin, int32_t end, Mask& m);
  void removeStopped(Mask& m) const;
  void step(const Instruction& in, const Mask& m);
  void runLoop(int32_t pc, Mask& m);
  void runIlluminance(int32_t pc, Mask& m);
  void runIlluminate(int32_t pc, Mask& m);
  void stop(const Instruction& in, Mask& m);
};

bool anySet(const Mask& m);
// The instructions that work per vertex on whole values (dot, cross, matrices,
// tuples, arrays, select): machine_ops.cpp.
void stepOther(Machine& m, const Instruction& in, const Mask& mask);
// Whether a light belongs to an illuminance category ("name", "-name" for not).
bool lightInCategory(const LightShader& light, const std::string& category);

}  // namespace reyes::sl
