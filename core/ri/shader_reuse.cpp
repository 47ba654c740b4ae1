#include "core/ri/shader_reuse.h"

#include <algorithm>

namespace reyes {

namespace {

bool sameDeclaration(const Declaration& a, const Declaration& b) {
  return a.storage == b.storage && a.type == b.type && a.arraySize == b.arraySize;
}

template <class T, size_t N>
bool sameArray(const T (&a)[N], const T (&b)[N]) {
  return std::equal(a, a + N, b);
}

}  // namespace

bool sameParamValues(const ParamList& a, const ParamList& b) {
  const auto& x = a.params();
  const auto& y = b.params();
  if (x.size() != y.size()) return false;
  for (size_t k = 0; k < x.size(); ++k)
    if (x[k].name != y[k].name || !sameDeclaration(x[k].decl, y[k].decl) || x[k].numbers != y[k].numbers ||
        x[k].strings != y[k].strings)
      return false;
  return true;
}

bool sameShaderSetup(const sl::ShaderSetup& a, const sl::ShaderSetup& b) {
  const sl::OptionValues &p = a.options, &q = b.options;
  return a.cameraFromShader == b.cameraFromShader && a.cameraFromWorld == b.cameraFromWorld &&
         a.nearClip == b.nearClip && a.farClip == b.farClip && a.namedSpaces == b.namedSpaces &&
         a.textures == b.textures && sameArray(p.format, q.format) && p.frameAspectRatio == q.frameAspectRatio &&
         sameArray(p.cropWindow, q.cropWindow) && sameArray(p.depthOfField, q.depthOfField) &&
         sameArray(p.shutter, q.shutter) && sameArray(p.clipping, q.clipping) && sameParamValues(p.user, q.user);
}

}  // namespace reyes
