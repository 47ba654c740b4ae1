#include "core/sl/sl_shader.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>

#include "core/shading/surface_outputs.h"
#include "core/sl/light_reach.h"
#include "core/sl/machine.h"
#include "core/sl/messages.h"
#include "core/util/diagnostics.h"
#include "core/util/quote.h"

namespace reyes::sl {

namespace {

struct BoundValue {
  std::vector<float> numbers;
  std::vector<std::string> strings;
};

// The scene's value for each parameter it sets, in the shader's terms (points,
// vectors and normals in camera space).
std::map<int32_t, BoundValue> bindParams(const Program& prog, const ParamList& params, const ShaderSetup& setup,
                                         const std::string& request, const FileLoc& loc) {
  std::map<int32_t, BoundValue> out;
  for (const ParamInfo& pa : prog.params) {
    const Register& r = prog.regs[size_t(pa.reg)];
    const Param* p = params.find(r.name);
    if (!p) continue;
    const FileLoc at = p->loc.file || p->loc.line > 0 ? p->loc : loc;
    auto fail = [&](const std::string& what) {
      throw RibError(at, request, prog.name + ": parameter " + quote(r.name) + " " + what);
    };
    BoundValue v;
    const size_t elems = size_t(r.elements());
    if (r.type.base == Base::String) {
      if (!p->decl.isString() || p->strings.size() != elems)
        fail("expects " + std::to_string(elems) + " string" + (elems > 1 ? "s" : ""));
      v.strings = p->strings;
    } else {
      const size_t comps = size_t(r.components());
      if (p->decl.isString() || p->numbers.size() != comps * elems)
        fail("expects " + std::to_string(comps * elems) + " number" + (comps * elems > 1 ? "s" : "") + " (" +
             typeName(r.type) + "), got " + std::to_string(p->size()));
      for (double d : p->numbers)
        if (!std::isfinite(d)) fail("must be finite");
      for (size_t e = 0; e < elems; ++e) {
        glm::dvec3 x(0.0);
        if (comps == 3) x = glm::dvec3(p->numbers[e * 3], p->numbers[e * 3 + 1], p->numbers[e * 3 + 2]);
        const glm::dmat4& T = setup.cameraFromShader;
        if (r.type.base == Base::Point) {
          const glm::dvec4 h = T * glm::dvec4(x, 1.0);
          x = glm::dvec3(h) / (h.w != 0.0 ? h.w : 1.0);
        } else if (r.type.base == Base::Vector) {
          x = glm::dmat3(T) * x;
        } else if (r.type.base == Base::Normal) {
          x = glm::dmat3(glm::transpose(glm::inverse(T))) * x;
        }
        if (comps == 3) {
          for (int c = 0; c < 3; ++c) v.numbers.push_back(float(x[c]));
        } else {
          for (size_t c = 0; c < comps; ++c) v.numbers.push_back(float(p->numbers[e * comps + c]));
        }
      }
    }
    out[pa.reg] = std::move(v);
  }
  return out;
}

// What the interpreter derives from a program (its Plan and the messages it
// reads), made once per program, not per instance: a scene of 4000
// `Surface "plastic"` requests would otherwise make it 4000 times, 15 M
// instructions of its load.
struct ProgramAnalysis {
  explicit ProgramAnalysis(const Program& p) : plan(std::make_shared<const Plan>(p)), reads(MessageReads::scan(p)) {}
  std::shared_ptr<const Plan> plan;
  MessageReads reads;
};

std::shared_ptr<const ProgramAnalysis> analysisOf(const std::shared_ptr<const Program>& program) {
  // Keyed by the program's address while it lives: an entry whose program
  // is gone is made again (its address may be reused) or dropped.
  struct Entry {
    std::weak_ptr<const Program> program;
    std::shared_ptr<const ProgramAnalysis> analysis;
  };
  static std::mutex mutex;
  static std::map<const Program*, Entry> analyses;
  std::lock_guard lock(mutex);
  auto it = analyses.find(program.get());
  if (it != analyses.end() && it->second.program.lock() == program) return it->second.analysis;
  for (auto e = analyses.begin(); e != analyses.end();) e = e->second.program.expired() ? analyses.erase(e) : std::next(e);
  auto analysis = std::make_shared<const ProgramAnalysis>(*program);
  analyses[program.get()] = {program, analysis};
  return analysis;
}

// The state a shader instance shares by all the grids it shades.
class Instance final : public MessageSource {
 public:
  Instance(std::shared_ptr<const Program> program, std::map<int32_t, BoundValue> bound, ShaderSetup setup)
      : prog_(std::move(program)),
        analysis_(analysisOf(prog_)),
        bound_(std::move(bound)),
        setup_(std::move(setup)) {}

  const Program& program() const override { return *prog_; }
  const Plan& plan() const { return *analysis_->plan; }
  const MessageReads& reads() const override { return analysis_->reads; }
  std::shared_ptr<const ShaderMessages> startValues(const ShadingGrid& grid) const override;
  // A machine for one grid of n vertices; its messages on board (null: ctx's).
  Machine machine(ShadingContext* ctx, const ShadingGrid* grid, size_t n, MessageBoard* board = nullptr) const {
    return Machine(*prog_, n, environment(ctx, grid, board), analysis_->plan);
  }

  Environment environment(ShadingContext* ctx, const ShadingGrid* grid, MessageBoard* board) const {
    Environment env;
    env.shading = ctx;
    env.grid = grid;
    env.board = board ? board : ctx ? &ctx->messageBoard() : nullptr;
    env.cameraFromShader = setup_.cameraFromShader;
    env.cameraFromWorld = setup_.cameraFromWorld;
    env.textures = setup_.textures.get();
    env.nearClip = setup_.nearClip;
    env.farClip = setup_.farClip;
    env.print = setup_.print;
    env.options = &setup_.options;
    const auto* spaces = &setup_.namedSpaces;
    env.namedSpace = [spaces](const std::string& name, glm::dmat4& m) {
      auto it = spaces->find(name);
      if (it == spaces->end()) return false;
      m = it->second;
      return true;
    };
    env.report = [this, ctx](const Instruction& in, const std::string& message) {
      if (reported_.exchange(true)) return;
      FileLoc loc;
      if (in.file >= 0) loc.file = std::make_shared<const std::string>(prog_->files[size_t(in.file)]);
      loc.line = in.line;
      loc.column = in.column;
      std::string text = prog_->kind + " shader " + quote(prog_->name) + ": " + message;
      if (setup_.report) setup_.report(loc, text);
      if (ctx) {
        ctx->noteError(loc, std::move(text));
      } else {
        std::lock_guard lock(pendingMutex_);
        pending_.push_back({loc, std::move(text)});
      }
    };
    return env;
  }

  // Parameters (the scene's values, or their defaults), then the body.
  void run(Machine& m, const Mask& mask) const {
    runParams(m, mask);
    m.run(prog_->mainBegin, int32_t(prog_->code.size()), mask);
  }
  void runParams(Machine& m, const Mask& mask) const {
    for (const ParamInfo& pa : prog_->params) {
      auto it = bound_.find(pa.reg);
      if (it == bound_.end()) {
        m.run(pa.initBegin, pa.initEnd, mask);
      } else if (prog_->regs[size_t(pa.reg)].type.base == Base::String) {
        for (size_t e = 0; e < it->second.strings.size(); ++e) m.str(pa.reg, int(e)) = it->second.strings[e];
      } else {
        m.fill(pa.reg, it->second.numbers);
      }
    }
  }

 private:
  std::shared_ptr<const Program> prog_;
  std::shared_ptr<const ProgramAnalysis> analysis_;
  std::map<int32_t, BoundValue> bound_;
  ShaderSetup setup_;
  mutable std::atomic<bool> reported_{false};
  mutable std::mutex pendingMutex_;
  mutable std::vector<ShadingContext::ShaderError> pending_;

 public:
  // A light's error, waiting for the context it lit.
  void drainInto(ShadingContext& ctx) const {
    std::lock_guard lock(pendingMutex_);
    for (auto& e : pending_) ctx.noteError(e.loc, e.message);
    pending_.clear();
  }
};

void loadTriple(Machine& m, int32_t reg, const GridVar<glm::vec3>& var, const glm::vec3& fallback) {
  const size_t count = m.vstep(reg) ? m.size() : 1;
  float *x = m.ptr(reg, 0, 0), *y = m.ptr(reg, 0, 1), *z = m.ptr(reg, 0, 2);
  m.markSet(reg);
  if (var.values.size() < count) {
    const glm::vec3 v = var.present() ? var[0] : fallback;
    std::fill(x, x + count, v.x);
    std::fill(y, y + count, v.y);
    std::fill(z, z + count, v.z);
    return;
  }
  const glm::vec3* v = var.values.data();
  for (size_t i = 0; i < count; ++i) x[i] = v[i].x, y[i] = v[i].y, z[i] = v[i].z;
}
void loadFloat(Machine& m, int32_t reg, const GridVar<float>& var, float fallback) {
  const size_t count = m.vstep(reg) ? m.size() : 1;
  float* d = m.ptr(reg);
  m.markSet(reg);
  if (var.values.size() < count) std::fill(d, d + count, var.present() ? var[0] : fallback);
  else std::copy(var.values.begin(), var.values.begin() + ptrdiff_t(count), d);
}
void loadUniform(Machine& m, int32_t reg, std::initializer_list<float> v) { m.fill(reg, std::vector<float>(v)); }
// I: the grid's, or P - E.
void loadIncident(Machine& m, int32_t reg, const ShadingGrid& g) {
  const size_t n = m.size();
  if (g.I.present() && g.I.values.size() == n) {
    loadTriple(m, reg, g.I, glm::vec3(0.0f));
    return;
  }
  const size_t count = m.vstep(reg) ? n : 1;
  float *x = m.ptr(reg, 0, 0), *y = m.ptr(reg, 0, 1), *z = m.ptr(reg, 0, 2);
  m.markSet(reg);
  for (size_t i = 0; i < count; ++i) {
    const glm::vec3 d = (g.P.present() ? g.P[i] : glm::vec3(0.0f)) - g.E;
    x[i] = d.x, y[i] = d.y, z[i] = d.z;
  }
}

// The grid's variables into the shader's global registers, those it reads
// before it writes them (Machine::loads).
void loadGlobals(Machine& m, const ShadingGrid& g) {
  for (const GlobalUse& use : m.program().globals) {
    if (!m.loads(use.reg)) continue;
    const std::string& k = use.name;
    if (k == "P" || k == "Ps") loadTriple(m, use.reg, g.P, glm::vec3(0.0f));
    else if (k == "N") loadTriple(m, use.reg, g.N.present() ? g.N : g.Ng, glm::vec3(0.0f));
    else if (k == "Ng") loadTriple(m, use.reg, g.Ng, glm::vec3(0.0f));
    else if (k == "I") loadIncident(m, use.reg, g);
    else if (k == "E") loadUniform(m, use.reg, {g.E.x, g.E.y, g.E.z});
    else if (k == "Cs") loadTriple(m, use.reg, g.Cs, glm::vec3(1.0f));
    else if (k == "Os") loadTriple(m, use.reg, g.Os, glm::vec3(1.0f));
    else if (k == "Ci") loadTriple(m, use.reg, g.Ci, glm::vec3(0.0f));
    else if (k == "Oi") loadTriple(m, use.reg, g.Oi.present() ? g.Oi : g.Os, glm::vec3(1.0f));
    else if (k == "s") loadFloat(m, use.reg, g.s, 0.0f);
    else if (k == "t") loadFloat(m, use.reg, g.t, 0.0f);
    else if (k == "u") loadFloat(m, use.reg, g.u, 0.0f);
    else if (k == "v") loadFloat(m, use.reg, g.v, 0.0f);
    else if (k == "du") loadUniform(m, use.reg, {g.du});
    else if (k == "dv") loadUniform(m, use.reg, {g.dv});
    else if (k == "dPdu") loadTriple(m, use.reg, g.dPdu, glm::vec3(0.0f));
    else if (k == "dPdv") loadTriple(m, use.reg, g.dPdv, glm::vec3(0.0f));
    else if (k == "ncomps") loadUniform(m, use.reg, {3.0f});
    else if (k == "alpha") {
      auto it = g.user.find("alpha");
      GridVar<float> alpha;
      if (it != g.user.end()) alpha.values = it->second.values;
      loadFloat(m, use.reg, alpha, 1.0f);
    }
  }
}

std::shared_ptr<const ShaderMessages> Instance::startValues(const ShadingGrid& grid) const {
  // No board: messages in its defaults find nothing (no shader asks back).
  Machine m = machine(nullptr, &grid, grid.size(), nullptr);
  loadGlobals(m, grid);
  runParams(m, Mask(grid.size(), 1));
  NameSet all;
  all.all = true;
  return std::make_shared<const SlMessages>(m, all);
}

// A triple register's components, read at vertex i.
struct TripleReader {
  const float *x, *y, *z;
  size_t vs;
  TripleReader(Machine& m, int32_t reg)
      : x(m.ptr(reg, 0, 0)), y(m.ptr(reg, 0, 1)), z(m.ptr(reg, 0, 2)), vs(m.vstep(reg)) {}
  glm::vec3 operator[](size_t i) const { return glm::vec3(x[i * vs], y[i * vs], z[i * vs]); }
};

int32_t globalReg(const Program& p, const char* name) {
  for (auto& g : p.globals)
    if (g.name == name) return g.reg;
  return -1;
}

// The register of a global the shader assigns, or -1.
int32_t writtenReg(const Program& p, const char* name) {
  for (auto& g : p.globals)
    if (g.name == name && g.written) return g.reg;
  return -1;
}

// Copies a written triple global back into the grid where the run flag is
// set. A non-finite result keeps the value the grid had (a displaced point
// stays where it was) and is counted for the renderer's NaN report.
void storeTriple(Machine& m, const Mask& mask, int32_t reg, GridVar<glm::vec3>& out, ShadingContext& ctx) {
  if (reg < 0) return;
  if (out.values.size() != m.size()) {
    const glm::vec3 v = out.present() ? out[0] : glm::vec3(0.0f);
    out.setVarying(m.size(), v);
  }
  const TripleReader value(m, reg);
  for (size_t i = 0; i < m.size(); ++i) {
    if (!mask[i]) continue;
    const glm::vec3 v = value[i];
    if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) &&
        std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}) <= 1e30f)
      out.values[i] = v;
    else
      ctx.noteNonFinite();
  }
}

// Runs a shader (self, on the context's message board) over the grid's run
// vertices, its globals loaded, and writes back the two triple globals it
// may set (P and N, or Ci and Oi).
void runAndStore(const Instance& inst, const void* self, ShadingContext& ctx, Machine& m, const char* first,
                 GridVar<glm::vec3>& a, const char* second, GridVar<glm::vec3>& b) {
  loadGlobals(m, ctx.grid());
  const Mask mask = ctx.runFlags();
  {
    OnBoard posted(ctx.messageBoard(), self, m, inst);
    inst.run(m, mask);
  }
  storeTriple(m, mask, writtenReg(inst.program(), first), a, ctx);
  storeTriple(m, mask, writtenReg(inst.program(), second), b, ctx);
}

class SlDisplacementShader final : public DisplacementShader {
 public:
  explicit SlDisplacementShader(std::shared_ptr<Instance> inst) : inst_(std::move(inst)) {}
  const std::string& name() const override { return inst_->program().name; }
  bool writesNormal() const override { return writtenReg(inst_->program(), "N") >= 0; }
  bool writesPosition() const override { return writtenReg(inst_->program(), "P") >= 0; }
  const Instance& instance() const { return *inst_; }

  void displace(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    Machine m = inst_->machine(&ctx, &g, g.size());
    runAndStore(*inst_, static_cast<const DisplacementShader*>(this), ctx, m, "P", g.P, "N", g.N);
  }

 private:
  std::shared_ptr<Instance> inst_;
};

class SlVolumeShader final : public VolumeShader {
 public:
  explicit SlVolumeShader(std::shared_ptr<Instance> inst) : inst_(std::move(inst)) {}
  const std::string& name() const override { return inst_->program().name; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    Machine m = inst_->machine(&ctx, &g, g.size());
    runAndStore(*inst_, static_cast<const VolumeShader*>(this), ctx, m, "Ci", g.Ci, "Oi", g.Oi);
  }
  const Instance& instance() const { return *inst_; }

 private:
  std::shared_ptr<Instance> inst_;
};

class SlImagerShader final : public ImagerShader {
 public:
  explicit SlImagerShader(std::shared_ptr<Instance> inst) : inst_(std::move(inst)) {}
  const std::string& name() const override { return inst_->program().name; }

  void image(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    Machine m = inst_->machine(&ctx, &g, g.size());
    runAndStore(*inst_, static_cast<const ImagerShader*>(this), ctx, m, "Ci", g.Ci, "Oi", g.Oi);
    const Mask mask = ctx.runFlags();
    if (const int32_t a = writtenReg(inst_->program(), "alpha"); a >= 0) {
      GridUserVar& alpha = g.user["alpha"];
      alpha.components = 1;
      alpha.values.resize(g.size(), 1.0f);
      const size_t vs = m.vstep(a);
      const float* value = m.ptr(a);
      for (size_t i = 0; i < g.size(); ++i)
        if (mask[i]) alpha.values[i] = value[i * vs];
    }
  }

 private:
  std::shared_ptr<Instance> inst_;
};

class SlSurfaceShader final : public SurfaceShader {
 public:
  explicit SlSurfaceShader(std::shared_ptr<Instance> inst) : inst_(std::move(inst)) {}
  const std::string& name() const override { return inst_->program().name; }
  bool opacityIsOs() const override { return inst_->program().opacityIsOs; }
  const Instance& instance() const { return *inst_; }

  void shade(ShadingContext& ctx) const override {
    ShadingGrid& g = ctx.grid();
    const Program& p = inst_->program();
    Machine m = inst_->machine(&ctx, &g, g.size());
    loadGlobals(m, g);
    const Mask mask = ctx.runFlags();
    {
      OnBoard posted(ctx.messageBoard(), static_cast<const SurfaceShader*>(this), m, *inst_);
      inst_->run(m, mask);
    }
    prepareOutputs(g);
    const int32_t ci = globalReg(p, "Ci"), oi = globalReg(p, "Oi");
    if (oi >= 0) {
      const TripleReader Oi(m, oi);
      for (size_t i = 0; i < g.size(); ++i)
        if (mask[i]) g.Oi.values[i] = finiteOrZero(ctx, Oi[i]);
    } else {
      for (size_t i = 0; i < g.size(); ++i)
        if (mask[i]) g.Oi.values[i] = finiteOrZero(ctx, g.Os.present() ? g.Os[i] : glm::vec3(1.0f));
    }
    if (ci >= 0) {
      const TripleReader Ci(m, ci);
      for (size_t i = 0; i < g.size(); ++i)
        if (mask[i]) g.Ci.values[i] = finiteOrZero(ctx, Ci[i]);
    } else {
      for (size_t i = 0; i < g.size(); ++i)
        if (mask[i]) g.Ci.values[i] = glm::vec3(0.0f);
    }
  }

 private:
  std::shared_ptr<Instance> inst_;
};

class SlLightShader final : public LightShader {
 public:
  explicit SlLightShader(std::shared_ptr<Instance> inst) : inst_(std::move(inst)) {}
  const std::string& name() const override { return inst_->program().name; }
  bool isAmbient() const override { return inst_->program().isAmbientLight; }

  void illuminate(const ShadingGrid& grid, const std::vector<uint8_t>& runFlags, std::vector<glm::vec3>& L,
                  std::vector<glm::vec3>& Cl) const override {
    shine(grid, runFlags, L, Cl, nullptr, nullptr);
  }
  void illuminateGrid(ShadingContext& ctx, ShadingContext::LightValues& values) const override {
    shine(ctx.grid(), ctx.runFlags(), values.L, values.Cl, &ctx.messageBoard(), &values.messages);
  }
  const Instance& instance() const { return *inst_; }

  // Runs the light; with a board, it reads the other shaders' messages there
  // and leaves in *messages its parameters that the running shader reads.
  void shine(const ShadingGrid& grid, const std::vector<uint8_t>& runFlags, std::vector<glm::vec3>& L,
             std::vector<glm::vec3>& Cl, MessageBoard* board, std::shared_ptr<const ShaderMessages>* messages) const {
    const Program& p = inst_->program();
    if (inst_->plan().gridFree) {
      illuminateOnce(grid, runFlags, L, Cl);
      if (messages && anySet(runFlags)) *messages = onceMessages_;  // set by illuminateOnce's call_once
      return;
    }
    Machine m = inst_->machine(nullptr, &grid, grid.size(), board);
    loadGlobals(m, grid);
    inst_->run(m, runFlags);
    if (board && messages) {
      const NameSet wanted = lightsourceReads(*board);
      if (!wanted.empty()) *messages = std::make_shared<const SlMessages>(m, wanted);
    }
    const int32_t l = globalReg(p, "L"), cl = globalReg(p, "Cl");
    // The light's L runs from the light to the surface; the renderer's from the surface to the light.
    const bool all = allSet(runFlags);
    if (l >= 0 && !p.isAmbientLight && all && m.vstep(l)) {
      const TripleReader from(m, l);
      for (size_t i = 0; i < grid.size(); ++i) L[i] = -glm::vec3(from.x[i], from.y[i], from.z[i]);
    } else if (l >= 0 && !p.isAmbientLight) {
      const TripleReader from(m, l);
      for (size_t i = 0; i < grid.size(); ++i)
        if (runFlags[i]) L[i] = -from[i];
    } else {
      for (size_t i = 0; i < grid.size(); ++i)
        if (runFlags[i]) L[i] = glm::vec3(0.0f);
    }
    if (cl >= 0 && all && m.vstep(cl)) {
      const TripleReader color(m, cl);
      for (size_t i = 0; i < grid.size(); ++i) Cl[i] = glm::vec3(color.x[i], color.y[i], color.z[i]);
    } else if (cl >= 0) {
      const TripleReader color(m, cl);
      for (size_t i = 0; i < grid.size(); ++i)
        if (runFlags[i]) Cl[i] = color[i];
    } else {
      for (size_t i = 0; i < grid.size(); ++i)
        if (runFlags[i]) Cl[i] = glm::vec3(0.0f);
    }
  }

  void takeErrors(ShadingContext& ctx) const override { inst_->drainInto(ctx); }

  bool mayReach(const glm::vec3& centre, float radius) const override { return reach_.mayReach(centre, radius); }
  // What the code proves about where the light can shine (light_reach.h),
  // with the parameters this instance binds.
  void analyseReach() {
    Machine m = inst_->machine(nullptr, nullptr, 1);
    inst_->runParams(m, Mask(1, 1));
    reach_ = analyseLightReach(m);
  }

  // A light whose results are the same at every vertex of every grid
  // (Plan::gridFree): one vertex run once, its L and Cl given to every vertex
  // that runs.
  void illuminateOnce(const ShadingGrid& grid, const std::vector<uint8_t>& runFlags, std::vector<glm::vec3>& L,
                      std::vector<glm::vec3>& Cl) const {
    if (!anySet(runFlags)) return;
    std::call_once(once_, [&] {
      const Program& p = inst_->program();
      Machine m = inst_->machine(nullptr, &grid, 1);
      loadGlobals(m, grid);
      inst_->run(m, Mask(1, 1));
      const int32_t l = globalReg(p, "L"), cl = globalReg(p, "Cl");
      onceL_ = l >= 0 && !p.isAmbientLight ? -TripleReader(m, l)[0] : glm::vec3(0.0f);
      onceCl_ = cl >= 0 ? TripleReader(m, cl)[0] : glm::vec3(0.0f);
      NameSet all;
      all.all = true;
      onceMessages_ = std::make_shared<const SlMessages>(m, all);  // the same at every vertex of every grid
    });
    for (size_t i = 0; i < grid.size(); ++i)
      if (runFlags[i]) L[i] = onceL_, Cl[i] = onceCl_;
  }

  std::string category;

 private:
  std::shared_ptr<Instance> inst_;
  mutable std::once_flag once_;
  mutable glm::vec3 onceL_{0.0f}, onceCl_{0.0f};
  mutable std::shared_ptr<const ShaderMessages> onceMessages_;
  LightReach reach_;
};

template <typename Sl, typename S>
const MessageSource* sourceOf(const S* shader) {
  const auto* sl = dynamic_cast<const Sl*>(shader);
  return sl ? &sl->instance() : nullptr;
}

}  // namespace

const MessageSource* messageSource(const SurfaceShader* s) { return sourceOf<SlSurfaceShader>(s); }
const MessageSource* messageSource(const DisplacementShader* s) { return sourceOf<SlDisplacementShader>(s); }
const MessageSource* messageSource(const VolumeShader* s) { return sourceOf<SlVolumeShader>(s); }
const MessageSource* messageSource(const LightShader* s) { return sourceOf<SlLightShader>(s); }

bool lightInCategory(const LightShader& light, const std::string& category) {
  const auto* sl = dynamic_cast<const SlLightShader*>(&light);
  const std::string own = sl ? sl->category : std::string();
  // "a,b" lists categories; "-a" means lights not in a.
  size_t start = 0;
  while (start <= category.size()) {
    size_t comma = category.find(',', start);
    if (comma == std::string::npos) comma = category.size();
    std::string want = category.substr(start, comma - start);
    const bool negate = !want.empty() && want[0] == '-';
    if (negate) want = want.substr(1);
    bool member = false;
    size_t s = 0;
    while (s <= own.size()) {
      size_t c = own.find(',', s);
      if (c == std::string::npos) c = own.size();
      member |= own.substr(s, c - s) == want;
      s = c + 1;
    }
    if (member != negate) return true;
    start = comma + 1;
  }
  return false;
}

std::shared_ptr<const SurfaceShader> makeSlSurface(std::shared_ptr<const Program> program, const ParamList& params,
                                                   const ShaderSetup& setup, const FileLoc& loc) {
  auto bound = bindParams(*program, params, setup, "Surface", loc);
  return std::make_shared<SlSurfaceShader>(std::make_shared<Instance>(std::move(program), std::move(bound), setup));
}

std::shared_ptr<const DisplacementShader> makeSlDisplacement(std::shared_ptr<const Program> program,
                                                             const ParamList& params, const ShaderSetup& setup,
                                                             const FileLoc& loc) {
  auto bound = bindParams(*program, params, setup, "Displacement", loc);
  return std::make_shared<SlDisplacementShader>(
      std::make_shared<Instance>(std::move(program), std::move(bound), setup));
}

std::shared_ptr<const VolumeShader> makeSlVolume(std::shared_ptr<const Program> program, const ParamList& params,
                                                 const ShaderSetup& setup, const FileLoc& loc) {
  auto bound = bindParams(*program, params, setup, "Atmosphere", loc);
  return std::make_shared<SlVolumeShader>(std::make_shared<Instance>(std::move(program), std::move(bound), setup));
}

std::shared_ptr<const ImagerShader> makeSlImager(std::shared_ptr<const Program> program, const ParamList& params,
                                                 const ShaderSetup& setup, const FileLoc& loc) {
  auto bound = bindParams(*program, params, setup, "Imager", loc);
  return std::make_shared<SlImagerShader>(std::make_shared<Instance>(std::move(program), std::move(bound), setup));
}

std::shared_ptr<const LightShader> makeSlLight(std::shared_ptr<const Program> program, const ParamList& params,
                                               const ShaderSetup& setup, const FileLoc& loc) {
  auto bound = bindParams(*program, params, setup, "LightSource", loc);
  std::string category;
  for (auto& [reg, v] : bound)
    if (program->regs[size_t(reg)].name == "__category" && !v.strings.empty()) category = v.strings[0];
  if (category.empty())
    for (auto& pa : program->params)
      if (program->regs[size_t(pa.reg)].name == "__category" && !pa.defaultStrings.empty())
        category = pa.defaultStrings[0];
  auto light = std::make_shared<SlLightShader>(std::make_shared<Instance>(std::move(program), std::move(bound), setup));
  light->category = category;
  light->analyseReach();
  return light;
}

}  // namespace reyes::sl
