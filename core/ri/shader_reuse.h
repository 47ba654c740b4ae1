#pragma once
// The shader instance a RIB's last identical request made, reused. Scenes
// repeat `Surface "plastic" "roughness" [0.08]` in thousands of attribute
// blocks; each request would make an instance of its own (its bound values,
// its copy of the world's setup: 660 bytes and more), all alike. A request
// naming the same program with the same values, in the same setup (shader
// space, world, named spaces, options), gets the last one again.
#include <memory>

#include "core/scene/params.h"
#include "core/sl/sl_shader.h"

namespace reyes {

// Whether two requests' parameter lists hold the same values: names,
// declarations, numbers and strings, in the same order.
bool sameParamValues(const ParamList& a, const ParamList& b);
// Whether two setups are the same but for their callbacks (a context makes
// those alike every time).
bool sameShaderSetup(const sl::ShaderSetup& a, const sl::ShaderSetup& b);

template <class Shader>
class ShaderReuse {
 public:
  // The instance last made, if it came from `program` with the same values
  // in the same setup; `params` are then marked used as the request that
  // made it had its own marked (unused ones are warned of alike).
  std::shared_ptr<const Shader> find(const std::shared_ptr<const sl::Program>& program, ParamList& params,
                                     const sl::ShaderSetup& setup) const {
    if (!shader_ || program != program_ || !sameParamValues(params, params_) || !sameShaderSetup(setup, setup_))
      return nullptr;
    for (size_t k = 0; k < params.params().size(); ++k) params.params()[k].used = params_.params()[k].used;
    return shader_;
  }
  // After making `shader` (its parameters marked used as binding them did).
  void remember(std::shared_ptr<const sl::Program> program, const ParamList& params, const sl::ShaderSetup& setup,
                std::shared_ptr<const Shader> shader) {
    program_ = std::move(program);
    params_ = params;
    setup_ = setup;
    shader_ = std::move(shader);
  }

 private:
  std::shared_ptr<const sl::Program> program_;
  ParamList params_;
  sl::ShaderSetup setup_;
  std::shared_ptr<const Shader> shader_;
};

}  // namespace reyes
