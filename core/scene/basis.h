#pragma once
// Bicubic patch basis matrices (RiBasis) and their step sizes.
#include <string>

#include <glm/glm.hpp>

namespace reyes {

struct Basis {
  // Row-major 4x4 as in the RenderMan spec: P(t) = [t^3 t^2 t 1] * M * [P0 P1 P2 P3]^T
  double m[4][4] = {};
  std::string name;  // "bezier", "b-spline", ... or "" for a user matrix

  static Basis bezier();
  static Basis bspline();
  static Basis catmullRom();
  static Basis hermite();
  static Basis power();
  // Returns false for an unknown name.
  static bool byName(const std::string& name, Basis* out);
  // The standard step that goes with a named basis (bezier 3, b-spline 1, ...).
  // Returns 0 for a name it does not know (a user matrix needs an explicit step).
  static int standardStep(const std::string& name);

  // The four blending weights at t (and their derivatives d/dt if dw is not
  // null): P(t) = sum_k w[k] * P_k.
  void weights(double t, double w[4], double dw[4] = nullptr) const;
};

}  // namespace reyes
