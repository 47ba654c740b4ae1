#include "core/film/imager.h"

#include <cmath>

#include "core/shading/shader.h"

namespace reyes {

void applyImager(const ImagerShader& imager, int x0, int y, int width, float* rgba, DiagnosticSink* sink) {
  if (width <= 0) return;
  thread_local ShadingGrid grid;
  grid.resize(width, 1);
  GridUserVar& alpha = grid.user["alpha"];
  alpha.components = 1;
  alpha.values.resize(size_t(width));
  grid.Ci.setVarying(size_t(width));
  grid.Oi.setVarying(size_t(width));
  grid.Cs.setUniform(glm::vec3(1.0f));
  grid.Os.setUniform(glm::vec3(1.0f));
  for (int i = 0; i < width; ++i) {
    const float* p = rgba + size_t(i) * 4;
    grid.P.values[size_t(i)] = glm::vec3(float(x0 + i) + 0.5f, float(y) + 0.5f, 0.0f);
    grid.Ci.values[size_t(i)] = glm::vec3(p[0], p[1], p[2]);
    grid.Oi.values[size_t(i)] = glm::vec3(p[3]);
    alpha.values[size_t(i)] = p[3];
  }
  static const std::vector<std::shared_ptr<const LightShader>> noLights;
  ShadingContext ctx(grid, noLights);
  imager.image(ctx);
  if (sink)
    for (const auto& e : ctx.errors()) sink->error(e.loc, "Imager", e.message);
  for (int i = 0; i < width; ++i) {
    float* p = rgba + size_t(i) * 4;
    const glm::vec3 c = grid.Ci.values[size_t(i)];
    const float a = grid.user["alpha"].values[size_t(i)];
    // A non-finite result keeps the pixel as it was.
    if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) p[0] = c.x, p[1] = c.y, p[2] = c.z;
    if (std::isfinite(a)) p[3] = a;
  }
}

}  // namespace reyes
