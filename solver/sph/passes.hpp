#pragma once
// Neighbour sweeps over fluid particles. Each accumulates some of the sums of PairTerms:
//   ContinuityPass  drho/dt                        (symplectic integrator, first sweep)
//   MomentumPass    dv/dt, XSPH and shifting       (symplectic integrator, second sweep)
//   FusedPass       both in one sweep              (Verlet integrator)
#include "neighbours/batched_neighbour_loop.hpp"
#include "sph/pair_terms.hpp"

namespace porosph {

enum class Sums { continuity = 1, momentum = 2, both = 3 };

// T: the terms the sweep is built for (sph/term_set.hpp).
template <int D, class Real, Sums What, TermSet T = TermSet::any>
struct FluidPass {
  ParticleView<D, Real> p;
  SphParams<D, Real> s;

  PSPH_HD_SWEEP void operator()(uint32_t i) const {
    using V = Vec<Real, D>;
    using PV = ParticleView<D, Real>;
    if (!Tag::is_fluid(p.tag[i]) || p.key[i] == p.grid.lost_key()) return;
    constexpr bool do_cont = (static_cast<int>(What) & 1) != 0;
    constexpr bool do_mom = (static_cast<int>(What) & 2) != 0;
    const PairTerms<D, Real, T> t(p, s, i);
    const V ri = p.rel(i);
    Real drho = Real(0);
    V acc = V::zero(), xs = V::zero();
    ShiftingSums<Real, D> sh;
    const auto visit = [&](uint32_t j, const V& rij, Real r2, Real rho_j) {
      const Neighbour<D, Real> nb = t.neighbour(j, rho_j);
      const PairKernel<D, Real> k = t.kernel(j, r2);
      if constexpr (do_cont) t.continuity(nb, rij, r2, k, drho);
      if constexpr (do_mom) t.momentum(nb, rij, r2, k, acc, xs, sh);
    };
    // In a fixed set i's own pair adds exactly zero to every sum (r_ij = 0, v_ij = 0, rho_i - rho_i = 0, and
    // no term that divides by r: the pairwise force is zero at r = 0, and an adaptive h, whose pair kernel
    // reads h_j, is in no fixed set), so its sweep visits it rather than test every candidate for it; the
    // generic sweep's sums stay the same bit for bit (TermSets). A periodic image of i lies beyond the
    // support (make_params: a periodic direction spans at least 2 reach + 1 cells).
    const auto self = [&] {
      if constexpr (PairTerms<D, Real, T>::kFixed)
        return EveryParticle{};
      else
        return i;
    }();
    for_each_sweep_neighbour(p.grid, p.cell_begin, p.key[i], p.xr, ri, s.search2, self, visit,
                             Candidates::fluid_and_walls);
    if constexpr (do_cont && !do_mom) p.set_drho(i, drho);
    if constexpr (do_mom) {
      acc += s.gravity;
      if (s.mp.driving) acc += s.mp.pressure_gradient * driving_pressure_coefficient(t.rho_i);
      if constexpr (do_cont)
        p.ad[i] = Lanes4<Real>::template make<D>(acc, drho);  // one 16-byte store
      else
        p.set_acc(i, acc);
      if (t.flow().xsph) PV::store(p.xsph, i, xs);
      if (t.shifting())
        PV::store(p.shift, i,
                  sh.velocity(s.mp.shift_a * t.h_i, sqrt_of(norm2(t.vi)), s.mp.shift_surface_threshold,
                              s.mp.shift_free_surface, s.mp.shift_interface));
    }
  }
};

template <int D, class Real, TermSet T = TermSet::any>
using ContinuityPass = FluidPass<D, Real, Sums::continuity, T>;
template <int D, class Real, TermSet T = TermSet::any>
using MomentumPass = FluidPass<D, Real, Sums::momentum, T>;
template <int D, class Real, TermSet T = TermSet::any>
using FusedPass = FluidPass<D, Real, Sums::both, T>;

}  // namespace porosph
