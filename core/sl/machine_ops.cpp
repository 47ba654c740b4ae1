// Instructions on whole values, one vertex at a time: their components are
// gathered, combined and scattered back.
#include <cmath>

#include "core/sl/machine.h"

namespace reyes::sl {

namespace {

void gather(Machine& M, int32_t r, size_t i, int e, float* out) {
  const Register& R = M.program().regs[size_t(r)];
  const size_t vs = M.vstep(r);
  for (int c = 0; c < R.components(); ++c) out[c] = M.ptr(r, e, c)[i * vs];
}

void scatter(Machine& M, int32_t r, size_t i, int e, const float* in) {
  const Register& R = M.program().regs[size_t(r)];
  const size_t vs = M.vstep(r);
  for (int c = 0; c < R.components(); ++c) M.ptr(r, e, c)[i * vs] = in[c];
}

// The index of an array element, clamped into the array (and reported).
int arrayIndex(Machine& M, const Instruction& in, int32_t arr, int32_t idx, size_t i) {
  const float f = M.ptr(idx)[i * M.vstep(idx)];
  const int len = M.program().regs[size_t(arr)].elements();
  if (!(f >= 0.0f) || !(f < float(len))) {
    M.fail(in, "array index " + std::to_string(int(f)) + " out of range [0, " + std::to_string(len - 1) + "]");
    return std::isfinite(f) && f >= float(len) ? len - 1 : 0;
  }
  return int(f);
}

}  // namespace

void stepOther(Machine& M, const Instruction& in, const Mask& m) {
  const Program& P = M.program();
  const Register& D = P.regs[size_t(in.dst >= 0 ? in.dst : in.a)];
  const size_t count = D.varying ? M.size() : 1;
  float a[16], b[16], c[16], r[16];
  for (size_t i = 0; i < count; ++i) {
    if (D.varying && !m[i]) continue;
    switch (in.op) {
      case Op::Dot:
        gather(M, in.a, i, 0, a);
        gather(M, in.b, i, 0, b);
        r[0] = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        break;
      case Op::Cross:
        gather(M, in.a, i, 0, a);
        gather(M, in.b, i, 0, b);
        r[0] = a[1] * b[2] - a[2] * b[1];
        r[1] = a[2] * b[0] - a[0] * b[2];
        r[2] = a[0] * b[1] - a[1] * b[0];
        break;
      case Op::MatMul:  // row vectors times matrices, as RenderMan writes them: (a*b)[row][col]
        gather(M, in.a, i, 0, a);
        gather(M, in.b, i, 0, b);
        for (int row = 0; row < 4; ++row)
          for (int col = 0; col < 4; ++col) {
            float s = 0.0f;
            for (int k = 0; k < 4; ++k) s += a[row * 4 + k] * b[k * 4 + col];
            r[row * 4 + col] = s;
          }
        break;
      case Op::FloatToMatrix:
        gather(M, in.a, i, 0, a);
        for (int k = 0; k < 16; ++k) r[k] = (k % 5 == 0) ? a[0] : 0.0f;
        break;
      case Op::MakeTuple:
        for (size_t k = 0; k < in.args.size() && k < 16; ++k) {
          gather(M, in.args[k], i, 0, a);
          r[k] = a[0];
        }
        break;
      case Op::ArrayGet: {
        const int e = arrayIndex(M, in, in.a, in.b, i);
        if (D.type.base == Base::String) {
          M.str(in.dst) = M.str(in.a, e);
          return;
        }
        gather(M, in.a, i, e, r);
        break;
      }
      case Op::ArraySet: {
        const int e = arrayIndex(M, in, in.a, in.b, i);
        if (D.type.base == Base::String) {
          M.str(in.a, e) = M.str(in.c);
          return;
        }
        const int comps = D.components();
        gather(M, in.c, i, 0, c);
        if (P.regs[size_t(in.c)].components() == 1)
          for (int k = 1; k < comps; ++k) c[k] = c[0];
        scatter(M, in.a, i, e, c);
        continue;
      }
      case Op::Select: {
        gather(M, in.a, i, 0, a);
        const int32_t src = a[0] != 0.0f ? in.b : in.c;
        if (D.type.base == Base::String) {
          M.str(in.dst) = M.str(src);
          return;
        }
        gather(M, src, i, 0, r);
        if (P.regs[size_t(src)].components() == 1)
          for (int k = 1; k < D.components(); ++k) r[k] = r[0];
        break;
      }
      default:
        return;
    }
    scatter(M, in.dst, i, 0, r);
  }
}

}  // namespace reyes::sl
