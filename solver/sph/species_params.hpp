#pragma once
// What the species functors need besides particle data, as one plain struct passed by value to CPU
// loops and GPU kernels. Kept apart from SphParams so that flow kernels do not carry the species tables.
#include "core/particle_tag.hpp"
#include "physics/diffusion.hpp"
#include "physics/miscibility.hpp"

namespace porosph {

template <class Real>
struct ReactionParams {
  uint32_t reactants, products;  // bit masks over species
  Real k;
};

template <class Real>
struct SpeciesParams {
  int n;  // species (0: no transport)
  PairAverage average;
  Real D[kMaxSpecies][kMaxPhases];  // diffusivity per species and phase
  int n_reactions;                  // the case's reactions and one per decaying species
  ReactionParams<Real> reaction[kMaxReactions];
  MiscibleLaw<Real> miscible;                // species that drive the reference density and mass
  uint32_t wall_fixed[kMaxGroups];           // per wall group, bit s: species s held at a value (else zero flux)
  Real wall_value[kMaxGroups][kMaxSpecies];  // that value
};

}  // namespace porosph
