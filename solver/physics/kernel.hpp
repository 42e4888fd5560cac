#pragma once
// Wendland C2 kernel (Wendland 1995), PHYSICS.md §1:
//   W(q) = alpha_D (1 - q/2)^4 (2q + 1),  q = r/h in [0, 2],
//   alpha_2 = 7 / (4 pi h^2),  alpha_3 = 21 / (16 pi h^3).
// Its gradient is written as grad_i W_ij = F(r) r_ij with F = -5 alpha_D / h^2 (1 - q/2)^3, so no pair
// needs a division by r.
#include "core/vec.hpp"

namespace porosph {

template <int D, class Real>
struct Wendland {
  static constexpr double pi = 3.14159265358979323846;
  static constexpr double alpha_unit = D == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);

  Real h, inv_h, half_inv_h, support2, alpha, grad_coef;

  PSPH_HD static Wendland make(Real h_) {
    Wendland k;
    k.h = h_;
    k.inv_h = Real(1) / h_;
    k.half_inv_h = Real(0.5) * k.inv_h;
    k.support2 = Real(4) * h_ * h_;
    Real hd = h_;
    for (int d = 1; d < D; ++d) hd *= h_;
    k.alpha = static_cast<Real>(alpha_unit) / hd;
    k.grad_coef = Real(-5) * k.alpha * k.inv_h * k.inv_h;
    return k;
  }

  PSPH_HD Real w(Real r2) const {
    const Real q = sqrt_of(r2) * inv_h;
    if (q >= Real(2)) return Real(0);
    const Real t = Real(1) - Real(0.5) * q;
    const Real t2 = t * t;
    return alpha * t2 * t2 * (Real(2) * q + Real(1));
  }
  // grad_i W_ij = f(r2) * r_ij. Zero beyond the support through the clamp of t = 1 - q/2, which is
  // <= 0 exactly where q >= 2: in the GPU sweeps one min instead of a compare, a select and q itself.
  PSPH_HD Real f(Real r2) const {
    const Real t_raw = Real(1) - sqrt_of(r2) * half_inv_h;
    const Real t = t_raw > Real(0) ? t_raw : Real(0);
    return grad_coef * t * t * t;
  }
  // Both at once: the interaction loop needs W (XSPH, walls) and F for most pairs.
  PSPH_HD void w_and_f(Real r2, Real& w_out, Real& f_out) const {
    const Real q = sqrt_of(r2) * inv_h;
    if (q >= Real(2)) {
      w_out = f_out = Real(0);
      return;
    }
    const Real t = Real(1) - Real(0.5) * q;
    const Real t3 = t * t * t;
    w_out = alpha * t3 * t * (Real(2) * q + Real(1));
    f_out = grad_coef * t3;
  }
};

}  // namespace porosph
