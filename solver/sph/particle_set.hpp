#pragma once
// Host-side particle data in id order: what case set-up builds, outputs write and backends upload.
#include <cstdint>
#include <vector>

#include "core/particle_tag.hpp"

namespace porosph {

struct ParticleSet {
  int dim = 2;
  std::vector<double> pos[3], vel[3];
  std::vector<double> rho, mass;
  std::vector<double> h;  // smoothing length, only from a run with an adaptive one (empty otherwise)
  std::vector<uint32_t> tag, id;
  std::vector<std::vector<double>> conc;  // per species, per particle [kg/m^3] (empty without species)

  size_t size() const { return rho.size(); }

  void add(const double x[3], const double v[3], double rho_, double mass_, uint32_t tag_) {
    for (int d = 0; d < 3; ++d) {
      pos[d].push_back(x[d]);
      vel[d].push_back(v[d]);
    }
    rho.push_back(rho_);
    mass.push_back(mass_);
    tag.push_back(tag_);
    id.push_back(static_cast<uint32_t>(id.size()));
  }
  size_t count(Kind k) const {
    size_t n = 0;
    for (uint32_t t : tag) n += Tag::kind(t) == k;
    return n;
  }
};

}  // namespace porosph
