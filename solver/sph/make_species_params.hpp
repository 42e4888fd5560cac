#pragma once
// TransportSetup -> SpeciesParams (host only).
#include <stdexcept>
#include <string>

#include "sph/physics_setup.hpp"
#include "sph/species_params.hpp"

namespace porosph {

inline uint32_t species_mask(const std::vector<int>& list) {
  uint32_t m = 0;
  for (int s : list) m |= 1u << s;
  return m;
}

template <class Real>
SpeciesParams<Real> make_species_params(const PhysicsSetup& s) {
  const TransportSetup& t = s.transport;
  if (static_cast<int>(t.species.size()) > kMaxSpecies)
    throw std::invalid_argument("at most " + std::to_string(kMaxSpecies) + " species are supported");
  const auto reactions = t.all_reactions();
  if (static_cast<int>(reactions.size()) > kMaxReactions)
    throw std::invalid_argument("at most " + std::to_string(kMaxReactions) + " reactions (decays included)");
  SpeciesParams<Real> p{};
  p.n = static_cast<int>(t.species.size());
  p.average = t.average;
  for (int k = 0; k < p.n; ++k) {
    const SpeciesSetup& sp = t.species[k];
    for (size_t ph = 0; ph < s.phases.size() && ph < sp.D.size(); ++ph) p.D[k][ph] = static_cast<Real>(sp.D[ph]);
    if (sp.density > 0) {
      p.miscible.species |= 1u << k;
      p.miscible.density[k] = static_cast<Real>(sp.density);
      p.miscible.inv_reference[k] = static_cast<Real>(1.0 / sp.reference);
    }
  }
  p.n_reactions = static_cast<int>(reactions.size());
  for (int r = 0; r < p.n_reactions; ++r) {
    p.reaction[r].reactants = species_mask(reactions[r].reactants);
    p.reaction[r].products = species_mask(reactions[r].products);
    p.reaction[r].k = static_cast<Real>(reactions[r].k);
  }
  for (size_t g = 0; g < s.groups.size() && g < static_cast<size_t>(kMaxGroups); ++g) {
    p.wall_fixed[g] = s.groups[g].fixed_species;
    for (size_t k = 0; k < s.groups[g].fixed_value.size() && k < static_cast<size_t>(kMaxSpecies); ++k)
      p.wall_value[g][k] = static_cast<Real>(s.groups[g].fixed_value[k]);
  }
  return p;
}

}  // namespace porosph
