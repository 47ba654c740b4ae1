#include "core/scene/basis.h"

namespace reyes {

namespace {
Basis make(const char* name, const double (&m)[4][4], double scale) {
  Basis b;
  b.name = name;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) b.m[r][c] = m[r][c] * scale;
  return b;
}
}  // namespace

// The matrices of the RenderMan Interface 3.2 (RiBezierBasis, ...), row-major,
// built once (every patch and quadric asks for one):
// P(t) = [t^3 t^2 t 1] * M * [P0 P1 P2 P3]^T.
Basis Basis::bezier() {
  static const double m[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}};
  static const Basis basis = make("bezier", m, 1.0);
  return basis;
}

Basis Basis::bspline() {
  static const double m[4][4] = {{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}};
  static const Basis basis = make("b-spline", m, 1.0 / 6.0);
  return basis;
}

Basis Basis::catmullRom() {
  static const double m[4][4] = {{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}};
  static const Basis basis = make("catmull-rom", m, 0.5);
  return basis;
}

Basis Basis::hermite() {
  static const double m[4][4] = {{2, 1, -2, 1}, {-3, -2, 3, -1}, {0, 1, 0, 0}, {1, 0, 0, 0}};
  static const Basis basis = make("hermite", m, 1.0);
  return basis;
}

Basis Basis::power() {
  static const double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  static const Basis basis = make("power", m, 1.0);
  return basis;
}

bool Basis::byName(const std::string& name, Basis* out) {
  Basis b;
  if (name == "bezier")
    b = bezier();
  else if (name == "b-spline" || name == "bspline")
    b = bspline();
  else if (name == "catmull-rom" || name == "catmullrom")
    b = catmullRom();
  else if (name == "hermite")
    b = hermite();
  else if (name == "power")
    b = power();
  else
    return false;
  if (out) *out = b;
  return true;
}

int Basis::standardStep(const std::string& name) {
  if (name == "bezier") return 3;
  if (name == "b-spline" || name == "bspline") return 1;
  if (name == "catmull-rom" || name == "catmullrom") return 1;
  if (name == "hermite") return 2;
  if (name == "power") return 4;
  return 0;  // a user matrix: the caller must give the step
}

void Basis::weights(double t, double w[4], double dw[4]) const {
  const double T[4] = {t * t * t, t * t, t, 1.0};
  const double dT[4] = {3.0 * t * t, 2.0 * t, 1.0, 0.0};
  for (int c = 0; c < 4; ++c) {
    double a = 0, d = 0;
    for (int r = 0; r < 4; ++r) {
      a += T[r] * m[r][c];
      d += dT[r] * m[r][c];
    }
    w[c] = a;
    if (dw) dw[c] = d;
  }
}

}  // namespace reyes
