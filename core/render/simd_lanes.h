#pragma once
// N floats or ints in one SIMD value (GCC and Clang vector extensions): 4
// lanes, which every x86-64 processor runs as SSE2, or 8, which a function
// compiled for AVX2 (its target attribute) runs as one AVX value. Lane by
// lane, the same operations give the same floats at either width, so code
// written over SimdLanes<N> gives the same answers at both.
//
// Every function taking or returning 8 lanes is always inlined (and so is
// the code calling it, into the AVX2 function that uses it): compiled on
// its own without AVX, it would pass them differently from an AVX caller.
// GCC's warning about that ABI (-Wpsabi) is therefore silenced here, and
// 8 lanes are passed by reference: its note for a parameter ignores the
// silencing.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace reyes {

template <int N>
struct SimdTypes;  // the vector types themselves (a vector's size cannot depend on N)
template <>
struct SimdTypes<4> {
  typedef float Float __attribute__((vector_size(16)));
  typedef int Int __attribute__((vector_size(16)));
};
template <>
struct SimdTypes<8> {
  typedef float Float __attribute__((vector_size(32)));
  typedef int Int __attribute__((vector_size(32)));
};

template <int N>
struct SimdLanes {
  using Float = typename SimdTypes<N>::Float;
  using Int = typename SimdTypes<N>::Int;

  // Lane k of a mask (all ones or all zeros) as bit k.
  __attribute__((always_inline)) static int bits(const Int& m) {
#if defined(__SSE2__)
    if constexpr (N == 4) {
      return __builtin_ia32_movmskps(reinterpret_cast<Float>(m));  // one instruction, not twelve
    } else {
      // Two halves: AVX's own movmsk may not be named outside AVX code.
      using Float4 = SimdTypes<4>::Float;
      using Int4 = SimdTypes<4>::Int;
      const Int4 low = __builtin_shufflevector(m, m, 0, 1, 2, 3), high = __builtin_shufflevector(m, m, 4, 5, 6, 7);
      return __builtin_ia32_movmskps(reinterpret_cast<Float4>(low)) |
             __builtin_ia32_movmskps(reinterpret_cast<Float4>(high)) << 4;
    }
#else
    int out = 0;
    for (int k = 0; k < N; ++k) out |= (m[k] & 1) << k;
    return out;
#endif
  }
  // 0, 1, ..., N - 1.
  __attribute__((always_inline)) static Int iota() {
    Int v{};
    for (int k = 0; k < N; ++k) v[k] = k;
    return v;
  }
  // std::min and std::max lane by lane: (b < a ? b : a) and (a < b ? b : a).
  __attribute__((always_inline)) static Float min(const Float& a, const Float& b) { return b < a ? b : a; }
  __attribute__((always_inline)) static Float max(const Float& a, const Float& b) { return a < b ? b : a; }
};

}  // namespace reyes

#pragma GCC diagnostic pop
