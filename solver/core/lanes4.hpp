#pragma once
// Four values of one particle stored side by side (a position and its density, a velocity and its
// pressure): a neighbour's state is then two 16-byte loads on the GPU instead of eight scattered 4-byte
// ones, which is what bounds the pair sweeps.
#include "core/vec.hpp"

namespace porosph {

template <class Real>
struct alignas(4 * sizeof(Real)) Lanes4 {
  Real c[4];

  // Lanes 0..D-1 as a vector.
  template <int D>
  PSPH_HD Vec<Real, D> head() const {
    Vec<Real, D> v;
    for (int d = 0; d < D; ++d) v[d] = c[d];
    return v;
  }
  template <int D>
  PSPH_HD static Lanes4 make(const Vec<Real, D>& v, Real w) {
    Lanes4 a;
    for (int d = 0; d < 3; ++d) a.c[d] = d < D ? v[d] : Real(0);
    a.c[3] = w;
    return a;
  }
};

// A neighbour's four values in one read-only load (see read_only in core/hd.hpp).
PSPH_HD Lanes4<float> read_only(const Lanes4<float>* p) {
#if PSPH_DEVICE_CODE
  const float4 v = __ldg(reinterpret_cast<const float4*>(p));
  return Lanes4<float>{{v.x, v.y, v.z, v.w}};
#else
  return *p;
#endif
}
// (double: the CPU backend only. The slot itself, not a copy: GCC put a copied slot on the stack and
// read it back, which lay on the path of every candidate's distance test; 4 % of the 2D sweep.)
PSPH_HD const Lanes4<double>& read_only(const Lanes4<double>* p) { return *p; }

}  // namespace porosph
