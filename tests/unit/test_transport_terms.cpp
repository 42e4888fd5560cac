// The species terms of physics/ on a regular lattice and in isolation: diffusion is a Laplacian and
// conserves the species amount pair by pair, the pair averages, mass-action rates, the mixing law, the
// time-step limits and the bound on the SPH Laplacian's largest eigenvalue that the limit relies on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/diffusion.hpp"
#include "physics/kernel.hpp"
#include "physics/miscibility.hpp"
#include "physics/reactions.hpp"
#include "physics/timestep.hpp"
#include "sph/species_setup.hpp"

using namespace porosph;

namespace {

// dC/dt at the origin of a square lattice (dp = 1, V = 1, rho = rho0) for C(x, y), diffusivity d.
template <class C>
double lattice_rate(double h_over_dp, PairAverage avg, double d, C conc) {
  const double h = h_over_dp, eta2 = 0.01 * h * h;
  const auto k = Wendland<2, double>::make(h);
  const int n = static_cast<int>(2 * h_over_dp) + 1;
  double rate = 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if (!i && !j) continue;
      const double r2 = i * i + j * j, f = k.f(r2);
      if (f == 0) continue;
      const double g = diffusion_pair_geometry(1.0, laplacian_weight(f, r2, 1.0 / eta2));
      rate += diffusion_pair(pair_diffusivity(avg, d, d), g, conc(0.0, 0.0), conc(double(i), double(j)));
    }
  return rate;
}

}  // namespace

TEST(TransportTerms, DiffusionIsALaplacianOnALattice) {
  // C = y^2 + x^2 / 2: Laplacian 3, so dC/dt = 3 D, within 1 % at h = 2 dp and h = 1.5 dp
  for (auto avg : {PairAverage::arithmetic, PairAverage::harmonic})
    for (double hdp : {2.0, 1.5})
      EXPECT_NEAR(lattice_rate(hdp, avg, 0.5, [](double x, double y) { return y * y + 0.5 * x * x; }), 1.5, 0.015);
  // a linear field does not diffuse
  EXPECT_NEAR(lattice_rate(2.0, PairAverage::harmonic, 1.0, [](double x, double y) { return 3 * x - y; }), 0.0, 1e-12);
}

TEST(TransportTerms, DiffusionConservesTheAmountPairByPair) {
  // V0_i dC_i/dt from j plus V0_j dC_j/dt from i vanish for any masses, densities and diffusivities
  const double mi = 2.0, mj = 3.5, rho_i = 1010, rho_j = 790, rho0_i = 1000, rho0_j = 800, ci = 0.7, cj = 0.2;
  const double r2 = 0.3, rdw = -1.7, eta2 = 0.01;
  for (auto avg : {PairAverage::arithmetic, PairAverage::harmonic}) {
    const double dij = pair_diffusivity(avg, 0.01, 0.002), dji = pair_diffusivity(avg, 0.002, 0.01);
    const double rate_i = (mi / rho_i) / (mi / rho0_i) *
                          diffusion_pair(dij, diffusion_pair_geometry(mj / rho_j, rdw / std::max(r2, eta2)), ci, cj);
    const double rate_j = (mj / rho_j) / (mj / rho0_j) *
                          diffusion_pair(dji, diffusion_pair_geometry(mi / rho_i, rdw / std::max(r2, eta2)), cj, ci);
    EXPECT_NEAR((mi / rho0_i) * rate_i + (mj / rho0_j) * rate_j, 0.0, 1e-15);
    EXPECT_LT(rate_i, 0.0);  // from high to low concentration
  }
}

TEST(TransportTerms, PairAverages) {
  EXPECT_DOUBLE_EQ(pair_diffusivity(PairAverage::arithmetic, 0.01, 0.0025), 0.0125);
  EXPECT_DOUBLE_EQ(pair_diffusivity(PairAverage::harmonic, 0.01, 0.0025), 4 * 0.01 * 0.0025 / 0.0125);
  EXPECT_DOUBLE_EQ(pair_diffusivity(PairAverage::harmonic, 0.3, 0.3), 0.6);  // equal D: 2 D either way
  EXPECT_EQ(pair_diffusivity(PairAverage::harmonic, 0.01, 0.0), 0.0);        // no flux into a non-diffusing phase
  EXPECT_EQ(pair_diffusivity(PairAverage::harmonic, 0.0, 0.0), 0.0);
}

TEST(TransportTerms, MassActionRates) {
  double c[kMaxSpecies] = {2.0, 3.0, 0.5};
  double rate[kMaxSpecies] = {};
  add_reaction(0.1, 0b011u, 0b100u, c, rate);  // A + B -> P at k C_A C_B = 0.6
  EXPECT_DOUBLE_EQ(rate[0], -0.6);
  EXPECT_DOUBLE_EQ(rate[1], -0.6);
  EXPECT_DOUBLE_EQ(rate[2], 0.6);
  add_reaction(2.0, 0b100u, 0u, c, rate);  // P decays at 2 C_P = 1, to nothing
  EXPECT_DOUBLE_EQ(rate[2], -0.4);
  double r2[kMaxSpecies] = {};
  add_reaction(1.0, 0b011u, 0b001u, c, r2);  // A catalyses: A + B -> A consumes B only
  EXPECT_DOUBLE_EQ(r2[0], 0.0);
  EXPECT_DOUBLE_EQ(r2[1], -6.0);
  EXPECT_DOUBLE_EQ(decay_constant_from_half_life(std::log(2.0)), 1.0);
}

TEST(TransportTerms, MixingLawIsTheVolumeWeightedMean) {
  MiscibleLaw<double> law{};
  law.species = 0b101u;  // species 0 and 2 are fluids of 800 and 1200 (C0 = 1 and 2)
  law.density[0] = 800, law.inv_reference[0] = 1.0;
  law.density[2] = 1200, law.inv_reference[2] = 0.5;
  const double none[kMaxSpecies] = {}, pure[kMaxSpecies] = {1.0}, mix[kMaxSpecies] = {0.25, 7.0, 1.0};
  EXPECT_DOUBLE_EQ(mixed_reference_density(law, 1000.0, none), 1000.0);
  EXPECT_DOUBLE_EQ(mixed_reference_density(law, 1000.0, pure), 800.0);
  // 1/4 of 800, 1/2 of 1200, 1/4 of the phase's 1000; species 1 (7.0) is passive
  EXPECT_DOUBLE_EQ(mixed_reference_density(law, 1000.0, mix), 0.25 * 800 + 0.5 * 1200 + 0.25 * 1000);
}

TEST(TransportTerms, TimestepLimits) {
  TimestepLimits c;
  const double h = 0.02;
  EXPECT_DOUBLE_EQ(stable_timestep(c, h, 1.0, 0, 0, 0, 0.01, 0), std::min(c.cfl * h, c.diffusion * h * h / 0.01));
  EXPECT_DOUBLE_EQ(stable_timestep(c, h, 1e-3, 0, 0, 0, 0, 2.0), c.reaction / 2.0);
  // the bound on the reaction rates: A + B -> P with C_B <= 3, and A's decay at 0.5
  TransportSetup t;
  t.species.resize(3);
  t.species[0].lambda = 0.5;
  t.reactions.push_back(ReactionSetup{{0, 1}, {2}, 2.0});
  EXPECT_DOUBLE_EQ(t.rate_bound({1.0, 3.0, 0.0}), 2.0 * 3.0 + 0.5);
}

TEST(TransportTerms, LaplacianEigenvalueBoundOfTheDiffusionLimit) {
  // the checkerboard mode (-1)^(i+j) is the fastest: its rate is the largest eigenvalue, and the
  // diffusion limit (physics/timestep.hpp) takes it below 7 D / h^2 at h = 1.3 .. 3 dp
  for (double hdp : {1.3, 2.0, 3.0}) {
    const double lam =
        -lattice_rate(hdp, PairAverage::harmonic, 1.0, [](double x, double y) { return std::cos(M_PI * (x + y)); });
    EXPECT_GT(lam * hdp * hdp, 6.0) << hdp;
    EXPECT_LT(lam * hdp * hdp, 7.0) << hdp;
  }
}
