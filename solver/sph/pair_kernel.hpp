#pragma once
// The kernel of one pair: the case's fixed h, or with an adaptive smoothing length the symmetric pair
// value h_ij = (h_i + h_j)/2 (physics/smoothing_length.hpp), which keeps every pair term antisymmetric.
#include "physics/smoothing_length.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
struct PairKernel {
  Wendland<D, Real> w;  // W and its gradient for this pair's h
  Real f;               // grad_i W_ij = f r_ij
  Real eta2;            // 0.01 h_ij^2, the regularisation of 1/r^2
  Real inv_eta2;        // 1 / eta2
};

// variable_h: the case's s.mp.variable_h, or a constant false from a sweep built without it (PairTerms);
// h_i: the smoothing length of i (s.h when fixed); hsml: every particle's (null when fixed).
template <int D, class Real>
PSPH_HD PairKernel<D, Real> pair_kernel(const SphParams<D, Real>& s, bool variable_h, Real h_i, const Real* hsml,
                                        uint32_t j, Real r2) {
  PairKernel<D, Real> k;
  if (!variable_h) {
    k.w = s.kernel;
    k.eta2 = s.eta2;
    k.inv_eta2 = s.inv_eta2;
#if !PSPH_DEVICE_CODE
    // The same F from the case's kernel itself: from the copy in k, GCC stored all 48 bytes of it to the
    // stack for every pair and loaded F's two coefficients back (the CPU's symplectic sweeps, 2-3 %,
    // bench/RESULTS.md 2026-12-22). Not on the GPU, whose 3D fluid sweep this form made 1 % slower
    // (H100, same call).
    k.f = s.kernel.f(r2);
    return k;
#endif
  } else {
    const Real h = pair_smoothing_length(h_i, read_only(hsml + j));
    k.w = Wendland<D, Real>::make(h);
    k.eta2 = Real(0.01) * h * h;
    k.inv_eta2 = Real(100) * k.w.inv_h * k.w.inv_h;
  }
  k.f = k.w.f(r2);
  return k;
}

}  // namespace porosph
