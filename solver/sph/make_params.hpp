#pragma once
// PhysicsSetup -> the POD structs that functors carry (host only).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sph/make_multiphase_params.hpp"
#include "sph/physics_setup.hpp"
#include "sph/sph_params.hpp"

namespace porosph {

template <int D, class Real>
SphParams<D, Real> make_sph_params(const PhysicsSetup& s) {
  if (static_cast<int>(s.phases.size()) > kMaxPhases)
    throw std::invalid_argument("at most " + std::to_string(kMaxPhases) + " phases are supported");
  if (static_cast<int>(s.groups.size()) > kMaxGroups)
    throw std::invalid_argument("at most " + std::to_string(kMaxGroups) + " wall groups are supported");
  SphParams<D, Real> p{};
  p.kernel = Wendland<D, Real>::make(static_cast<Real>(s.h));
  p.h = static_cast<Real>(s.h);
  p.eta2 = static_cast<Real>(s.eta2());
  p.inv_eta2 = static_cast<Real>(1.0 / s.eta2());
  const double B = s.use_shared_B ? s.shared_B() : 0.0;
  p.n_phases = static_cast<int>(s.phases.size());
  for (int i = 0; i < p.n_phases; ++i) {
    const auto& ph = s.phases[i];
    p.phase[i].eos = TaitEos<Real>::make(ph.rho0, ph.c0, ph.gamma, B, s.background_pressure);
    p.phase[i].nu = static_cast<Real>(ph.nu);
  }
  p.n_groups = static_cast<int>(s.groups.size());
  p.moving_walls = false;
  for (int g = 0; g < p.n_groups; ++g)
    for (int d = 0; d < D; ++d) {
      p.group[g].velocity[d] = static_cast<Real>(s.groups[g].velocity[d]);
      p.group[g].acceleration[d] = Real(0);
      p.moving_walls = p.moving_walls || p.group[g].velocity[d] != Real(0);
    }
  for (int d = 0; d < D; ++d) p.gravity[d] = static_cast<Real>(s.gravity[d]);
  p.pressure_form = s.pressure_form;
  p.continuity_form = s.continuity_form;
  p.laminar = s.laminar;
  p.artificial = s.artificial_alpha > 0;
  p.artificial_alpha = static_cast<Real>(s.artificial_alpha);
  p.xsph = s.xsph_eps > 0;
  p.xsph_eps = static_cast<Real>(s.xsph_eps);
  p.density_diffusion = s.density_diffusion;
  p.delta_h_c0 = static_cast<Real>(s.delta * s.h * s.max_c0());
  for (int i = 0; i < p.n_phases; ++i)
    for (int d = 0; d < D; ++d) {
      const double c0 = static_cast<double>(p.phase[i].eos.c0);  // the EOS's, which a shared B changes
      p.hydrostatic_gradient[i][d] =
          s.periodic[d] ? Real(0) : static_cast<Real>(s.phases[i].rho0 * s.gravity[d] / (c0 * c0));
    }
  p.search2 = static_cast<Real>(s.support() * s.support());
  p.mp = make_multiphase_params<D, Real>(s);
  return p;
}

// reach r: cells 1/r of a support wide, (2r + 1)^D of them around a particle (more cells, fewer candidates).
template <int D, class Real>
CellGrid<D, Real> make_grid(const PhysicsSetup& s, int reach = 1, bool cell_relative = true, SweepOptions sweep = {}) {
  CellGrid<D, Real> g{};
  g.reach = reach;
  g.row_sweep = sweep.by_rows;
  g.cull = sweep.cull;
  // the row masks and the x-ordered walk assume that every particle lies in its cell (no skin)
  g.row_masks = cell_relative && sweep.row_masks && s.skin == 0;
  g.cell_relative = cell_relative;
  // with a skin the cells must also hold the particles that have drifted up to skin / 2 out of them
  const double skin = s.skin * s.support();
  const double support = (s.support() + skin) / reach;
  g.skin = static_cast<Real>(skin);
  double total = 1;
  g.periodic_mask = 0;
  for (int d = 0; d < D; ++d) {
    const double L = s.domain_max[d] - s.domain_min[d];
    g.origin[d] = s.domain_min[d];
    g.length[d] = L;
    if (s.periodic[d]) {
      const int n = static_cast<int>(std::floor(L / support * (1 + 1e-12)));
      if (n < 2 * reach + 1)
        throw std::invalid_argument("periodic direction " + std::string(1, "xyz"[d]) + " is " + std::to_string(L) +
                                    " long but must span at least " + std::to_string(2 * reach + 1) +
                                    " neighbour cells of " + (skin > 0 ? "(2h + skin) / " : "2h / ") +
                                    std::to_string(reach) + " (" + std::to_string((2 * reach + 1) * support) + ")");
      g.ncell[d] = n;
      g.cell_size[d] = L / n;
      g.periodic_mask |= 1u << d;
    } else {
      g.ncell[d] = static_cast<int>(std::floor(L / support)) + 1;
      g.cell_size[d] = support;
    }
    g.inv_cell_size[d] = 1.0 / g.cell_size[d];
    g.cell_size_r[d] = static_cast<Real>(g.cell_size[d]);
    total *= g.ncell[d];
  }
  if (total > 2.0e9) throw std::invalid_argument("the domain holds too many cells (" + std::to_string(total) + ")");
  g.total_cells = static_cast<uint32_t>(total);
  // The order along x takes the sort key's spare bits, at most 8 (1/256 of a cell); with fewer than 3 the
  // slack would eat most of what the ordered walk saves.
  const int key_bits = bits_below(g.key_count());
  g.x_bits =
      cell_relative && sweep.x_order.value_or(false) && key_bits <= 29 && s.skin == 0 ? std::min(8, 32 - key_bits) : 0;
  g.x_order_scale = static_cast<Real>(std::ldexp(1.0, g.x_bits) / g.cell_size[0]);
  g.x_slack = static_cast<Real>(std::ldexp(g.cell_size[0], -g.x_bits));
  return g;
}

}  // namespace porosph
