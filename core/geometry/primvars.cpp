// Interpolating a surface piece's primitive variables over (u, v).
#include "core/geometry/primvars.h"

#include <algorithm>

namespace reyes {

void Primvar::evaluate(const float* u, const float* v, size_t n, float* out) const {
  const size_t c = size_t(components);
  switch (interp) {
    case Interp::Constant: {
      for (size_t k = 0; k < n; ++k)
        for (size_t m = 0; m < c; ++m) out[k * c + m] = m < values.size() ? float(values[m]) : 0.0f;
      return;
    }
    case Interp::Bilinear: {
      if (values.size() < 4 * c) break;
      const double* v00 = values.data();
      const double* v10 = v00 + c;
      const double* v01 = v10 + c;
      const double* v11 = v01 + c;
      for (size_t k = 0; k < n; ++k) {
        const double a = u[k], b = v[k];
        const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
        for (size_t m = 0; m < c; ++m)
          out[k * c + m] = float(w00 * v00[m] + w10 * v10[m] + w01 * v01[m] + w11 * v11[m]);
      }
      return;
    }
    case Interp::Custom: {
      if (!source) break;
      source->evaluate(u, v, n, out);
      return;
    }
    case Interp::Bicubic: {
      if (values.size() < 16 * c) break;
      for (size_t k = 0; k < n; ++k) {
        double wu[4], wv[4];
        uBasis.weights(u[k], wu);
        vBasis.weights(v[k], wv);
        for (size_t m = 0; m < c; ++m) {
          double sum = 0;
          for (int j = 0; j < 4; ++j) {
            double row = 0;
            for (int i = 0; i < 4; ++i) row += wu[i] * values[size_t(j * 4 + i) * c + m];
            sum += wv[j] * row;
          }
          out[k * c + m] = float(sum);
        }
      }
      return;
    }
  }
  std::fill(out, out + n * c, 0.0f);  // malformed (too few values): zeros, never garbage
}

}  // namespace reyes
