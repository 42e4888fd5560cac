#pragma once
// The transported species of a case in plain doubles (host only), as the case file describes them:
// diffusivity per phase, decay, parent in a chain, miscibility, and the reactions between species.
#include <algorithm>
#include <string>
#include <vector>

#include "physics/diffusion.hpp"

namespace porosph {

struct SpeciesSetup {
  std::string name;
  std::vector<double> D;  // diffusivity per phase [m^2/s]
  double lambda = 0;      // decay constant [1/s] (0: stable)
  int parent = -1;        // the species whose decay produces this one (-1: none)
  double density = 0;     // miscibility: reference density of the fluid this species marks (0: passive)
  double reference = 1;   // C0 of the miscibility law: C = C0 is that fluid undiluted
};

// An elementary reaction with unit stoichiometry: r = k prod C_reactants (physics/reactions.hpp).
struct ReactionSetup {
  std::vector<int> reactants;  // 1 (first order) or 2 (bimolecular) distinct species
  std::vector<int> products;
  double k = 0;
};

struct TransportSetup {
  std::vector<SpeciesSetup> species;
  std::vector<ReactionSetup> reactions;  // decays are not listed here (see SpeciesSetup::lambda)
  PairAverage average = PairAverage::harmonic;

  bool active() const { return !species.empty(); }
  bool miscible() const {
    return std::any_of(species.begin(), species.end(), [](const SpeciesSetup& s) { return s.density > 0; });
  }
  double max_D() const {
    double m = 0;
    for (const auto& s : species)
      for (double d : s.D) m = std::max(m, d);
    return m;
  }
  // The daughter of a species in a decay chain (-1: none).
  int daughter(int s) const {
    for (size_t k = 0; k < species.size(); ++k)
      if (species[k].parent == s) return static_cast<int>(k);
    return -1;
  }
  // Every reaction the species equation runs: the case's reactions, then one first-order reaction
  // parent -> daughter (or -> nothing) per decaying species.
  std::vector<ReactionSetup> all_reactions() const {
    std::vector<ReactionSetup> r = reactions;
    for (size_t s = 0; s < species.size(); ++s)
      if (species[s].lambda > 0) {
        ReactionSetup d;
        d.reactants = {static_cast<int>(s)};
        if (daughter(static_cast<int>(s)) >= 0) d.products = {daughter(static_cast<int>(s))};
        d.k = species[s].lambda;
        r.push_back(d);
      }
    return r;
  }
  // Bound on the largest first-order rate of any species (for the time step), from an upper bound of
  // each concentration: d(rate of a reaction)/dC_a = k prod_{b != a} C_b, summed over a's reactions.
  double rate_bound(const std::vector<double>& c_bound) const {
    std::vector<double> stiff(species.size(), 0.0);
    for (const auto& r : all_reactions())
      for (int a : r.reactants) {
        double d = r.k;
        for (int b : r.reactants)
          if (b != a) d *= c_bound[b];
        stiff[a] += d;
      }
    return stiff.empty() ? 0.0 : *std::max_element(stiff.begin(), stiff.end());
  }
};

}  // namespace porosph
