#pragma once
// The Shading Language's lighting functions over a whole grid: ambient(),
// diffuse(), specular() and the vector helpers the standard shaders use
// (normalize, faceforward). Each writes into a caller-provided array of
// grid-size entries, and only where the run flag is set; each light's L and Cl
// come from ShadingContext::light(), so a light runs once per grid however many
// of these functions read it.
//
// The definitions are those of the RenderMan Interface Specification 3.2:
//   diffuse(N)  = sum over lights with L in the hemisphere around N of
//                 Cl * normalize(L).N
//   specular(N, V, roughness) = the same sum of Cl * specularbrdf(normalize(L), N, V, roughness)
//   specularbrdf(L, N, V, roughness) = pow(max(0, N.normalize(L+V)), 1/roughness)
//   faceforward(N, I, Nref = Ng) = N flipped if needed so that I.Nref < 0
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "core/shading/shader.h"
#include "core/shading/varref.h"

namespace reyes {

// normalize() that returns zero for a zero, denormal or non-finite vector
// instead of NaN.
inline glm::vec3 safeNormalize(const glm::vec3& v) {
  const float len2 = glm::dot(v, v);
  if (!(len2 > 1e-30f) || !std::isfinite(len2)) return glm::vec3(0.0f);
  return v * (1.0f / std::sqrt(len2));
}

// The exponent of specularbrdf for a roughness: 8/roughness, as in PRMan,
// BMRT and Aqsis (whose source says it follows them), so that a highlight
// has the size users know from those renderers; +infinity for 0 (a
// mirror-sharp highlight that only H == N sees).
inline float specularExponent(float roughness) {
  return roughness > 0.0f ? 8.0f / roughness : INFINITY;
}

// specularbrdf with unit Ln, N, V and exponent = specularExponent(roughness).
inline float specularbrdf(const glm::vec3& Ln, const glm::vec3& N, const glm::vec3& V, float exponent) {
  const glm::vec3 H = safeNormalize(Ln + V);
  float nh = glm::dot(N, H);
  if (!(nh > 0.0f)) return 0.0f;
  nh = std::min(nh, 1.0f);  // rounding must not push pow(>1, large) towards infinity
  return std::pow(nh, exponent);
}

// Sum of the ambient lights' Cl.
void ambient(ShadingContext& ctx, std::span<glm::vec3> out);
// N: unit normals (faceforwarded, as the shader wants them lit).
void diffuse(ShadingContext& ctx, const VarRef<glm::vec3>& N, std::span<glm::vec3> out);
// V: unit vectors towards the viewer. roughness < 0 is treated as 0.
void specular(ShadingContext& ctx, const VarRef<glm::vec3>& N, const VarRef<glm::vec3>& V, float roughness,
              std::span<glm::vec3> out);

void normalize(const VarRef<glm::vec3>& in, const std::vector<uint8_t>& runFlags, std::span<glm::vec3> out);
// out = N flipped where I.Nref > 0 (kept where I.Nref == 0). out may alias N.
void faceforward(const VarRef<glm::vec3>& N, const VarRef<glm::vec3>& I, const VarRef<glm::vec3>& Nref,
                 const std::vector<uint8_t>& runFlags, std::span<glm::vec3> out);

// What the standard surfaces begin with, from the grid's N, Ng, I (I = P - E
// when the grid has no I; N falls back to Ng):
//   Nf = faceforward(normalize(N), I)     (Nref = Ng, or N when there is no Ng)
void frontNormal(ShadingContext& ctx, std::span<glm::vec3> Nf);
//   V = -normalize(I)
void viewVector(ShadingContext& ctx, std::span<glm::vec3> V);

}  // namespace reyes
