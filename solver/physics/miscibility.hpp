#pragma once
// Miscible fluids (PHYSICS.md §4; the seed's rho0 = rho0 (C/C0), m = m (C/C0)). A species s with a
// density rho_s marks the volume fraction phi_s = C_s / C0_s of a fluid of reference density rho_s in a
// particle whose phase has reference density rho_ph; the particle's reference density is the
// volume-weighted mean (ideal mixing):
//   rho0_i = rho_ph (1 - sum_s phi_s) + sum_s rho_s phi_s = rho_ph + sum_s (rho_s - rho_ph) C_s / C0_s
// A particle keeps its reference volume V0 = m/rho0 and its volume m/rho while C changes:
//   m_i <- m_i rho0_new / rho0_old,   rho_i <- rho_i rho0_new / rho0_old   (rho/rho0, hence p, unchanged)
// Diffusion conserves sum_i V0_i C_s,i (physics/diffusion.hpp), so the total mass sum_i V0_i rho0_i is
// conserved to round-off, and the fully mixed density is the volume-weighted mean of the fluids (V6).
#include "core/particle_tag.hpp"

namespace porosph {

template <class Real>
struct MiscibleLaw {
  uint32_t species = 0;             // bit s: species s drives the reference density
  Real density[kMaxSpecies];        // rho_s
  Real inv_reference[kMaxSpecies];  // 1 / C0_s
};

template <class Real>
PSPH_HD Real mixed_reference_density(const MiscibleLaw<Real>& law, Real rho_phase, const Real (&c)[kMaxSpecies]) {
  Real rho0 = rho_phase;
  PSPH_UNROLL
  for (int s = 0; s < kMaxSpecies; ++s)
    if ((law.species >> s) & 1u) rho0 += (law.density[s] - rho_phase) * c[s] * law.inv_reference[s];
  return rho0;
}

}  // namespace porosph
