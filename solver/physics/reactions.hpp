#pragma once
// Reaction terms of the concentration equation (PHYSICS.md §4 and §8), elementary mass-action kinetics
// with unit stoichiometry: a reaction with reactants R and products P runs at
//   r = k prod_{a in R} C_a          first order (A -> ...): r = k C_A; bimolecular (A + B -> ...): r = k C_A C_B
// and every reactant loses r, every product gains r (dC_a/dt -= r, dC_p/dt += r). Concentrations count
// amounts (kg/m^3 or mol/m^3 as the case chooses); k is in 1/s (first order) or m^3/(amount s).
//
// Radioactive decay (Bateman 1910) is the first-order case with k = lambda = ln 2 / T_half and the
// daughter as the product, which gives the seed's chain dC_n/dt = -lambda_n C_n + lambda_{n-1} C_{n-1}
// (PHYSICS.md §4 reads the seed's index typo as parent -> daughter).
#include <cmath>

#include "core/particle_tag.hpp"

namespace porosph {

// Species sets are bit masks (bit s: species s), which keeps the per-particle arrays in registers on
// the GPU (no dynamic indexing).
template <class Real>
PSPH_HD Real mass_action_rate(Real k, uint32_t reactants, const Real (&c)[kMaxSpecies]) {
  Real r = k;
  PSPH_UNROLL
  for (int s = 0; s < kMaxSpecies; ++s)
    if ((reactants >> s) & 1u) r *= c[s];
  return r;
}

// Adds one reaction's rate to dC/dt of its reactants (-r) and products (+r).
template <class Real>
PSPH_HD void add_reaction(Real k, uint32_t reactants, uint32_t products, const Real (&c)[kMaxSpecies],
                          Real (&rate)[kMaxSpecies]) {
  const Real r = mass_action_rate(k, reactants, c);
  PSPH_UNROLL
  for (int s = 0; s < kMaxSpecies; ++s)
    rate[s] += r * (static_cast<Real>((products >> s) & 1u) - static_cast<Real>((reactants >> s) & 1u));
}

// lambda = ln 2 / T_half (the seed's T_1/2 = -(1/lambda) ln(1/2)).
inline double decay_constant_from_half_life(double half_life) { return std::log(2.0) / half_life; }

}  // namespace porosph
