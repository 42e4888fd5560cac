#pragma once
// Random particles binned, sorted and given cell ranges as the CUDA stepper keeps them, for the tests of
// the batched neighbour loop (neighbours/batched_neighbour_loop.hpp): what each particle should see,
// by brute force over the minimum periodic image, against what a run of the loop saw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "sph/cell_keys.hpp"
#include "sph/make_params.hpp"

namespace porosph::test {

// What one particle saw: pairs, the sum of their j, of rho_j (whole numbers, so the sum is exact in any
// order), of r2 and of |r_ij|, and the largest |r2 - |r_ij|^2| (r2 must be r_ij's).
struct Seen {
  uint32_t pairs;
  unsigned long long sum_j, sum_rho;
  double sum_r2, sum_r, worst_r2;
};

template <int D>
struct BatchedCase {
  static constexpr double lo[3] = {-0.1, 0.2, 0.0}, hi[3] = {0.137, 0.31, 0.09};
  bool periodic[3];
  CellGrid<D, float> grid;
  std::vector<uint32_t> key, tag, begin;  // sorted by key, as the stepper keeps them
  std::vector<Lanes4<float>> xr;          // lane 3: rho = 1000 + index % 1000
  std::vector<double> pos[D];
  float support2;

  BatchedCase(const bool periodic_[3], uint32_t n, unsigned seed, int reach, bool cull) {
    PhysicsSetup s;
    s.dim = D;
    s.dp = 0.01;
    s.h = 0.013;
    for (int d = 0; d < 3; ++d) periodic[d] = periodic_[d];
    for (int d = 0; d < D; ++d) {
      s.domain_min[d] = lo[d];
      s.domain_max[d] = hi[d];
      s.periodic[d] = periodic[d];
    }
    grid = make_grid<D, float>(s, reach, true, SweepOptions{true, cull});
    support2 = static_cast<float>(4 * s.h * s.h);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0, 1);
    std::vector<uint32_t> k0(n), t0(n);
    std::vector<Lanes4<float>> x0(n);
    std::vector<double> p0[D];
    for (uint32_t i = 0; i < n; ++i) {
      t0[i] = Tag::make(u01(rng) < 0.33 ? Kind::wall : Kind::fluid, 0, 0);
      double x[D];
      float r[D];
      for (int d = 0; d < D; ++d) x[d] = lo[d] + (hi[d] - lo[d]) * u01(rng);
      bin_point(grid, x, Tag::is_wall(t0[i]), k0[i], r);
      for (int d = 0; d < D; ++d) {
        p0[d].push_back(x[d]);
        x0[i].c[d] = r[d];
      }
    }
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return k0[a] < k0[b]; });
    for (uint32_t k = 0; k < n; ++k) {
      key.push_back(k0[order[k]]);
      tag.push_back(t0[order[k]]);
      xr.push_back(x0[order[k]]);
      xr.back().c[3] = static_cast<float>(1000 + k % 1000);
      for (int d = 0; d < D; ++d) pos[d].push_back(p0[d][order[k]]);
    }
    // by binary search, independent of the backends' own
    for (uint32_t k = 0; k <= grid.key_count(); ++k)
      begin.push_back(static_cast<uint32_t>(std::lower_bound(key.begin(), key.end(), k) - key.begin()));
  }
  uint32_t size() const { return static_cast<uint32_t>(key.size()); }
  PSPH_HD static bool skipped(uint32_t i, uint32_t skip_every) { return skip_every && i % skip_every == 1; }

  // Every particle but the skipped ones against brute force; those with a pair this close to the
  // support (float positions may put it on either side) are left out.
  void compare(const std::vector<Seen>& seen, Candidates which, uint32_t skip_every) const {
    const uint32_t n = size();
    size_t pairs = 0, borderline = 0;
    for (uint32_t i = 0; i < n; ++i) {
      if (skipped(i, skip_every)) continue;
      Seen want{0, 0, 0, 0, 0, 0};
      bool near_edge = false;
      for (uint32_t j = 0; j < n; ++j) {
        if (j == i || (which == Candidates::fluid_only && !Tag::is_fluid(tag[j]))) continue;
        double r2 = 0;
        for (int d = 0; d < D; ++d) {
          double dx = pos[d][i] - pos[d][j];
          if (periodic[d]) dx -= (hi[d] - lo[d]) * std::round(dx / (hi[d] - lo[d]));
          r2 += dx * dx;
        }
        if (std::abs(r2 - support2) < 1e-5 * support2) near_edge = true;
        if (r2 >= support2) continue;
        ++want.pairs;
        want.sum_j += j;
        want.sum_rho += 1000 + j % 1000;
        want.sum_r2 += r2;
        want.sum_r += std::sqrt(r2);
      }
      if (near_edge) {
        ++borderline;
        continue;
      }
      const Seen& got = seen[i];
      ASSERT_EQ(got.pairs, want.pairs) << "particle " << i;
      ASSERT_EQ(got.sum_j, want.sum_j) << "particle " << i;
      ASSERT_EQ(got.sum_rho, want.sum_rho) << "particle " << i;
      // float cell-relative positions: a pair distance is good to a few float ulps of the support
      ASSERT_NEAR(got.sum_r2, want.sum_r2, 1e-5 * support2 * (1 + want.pairs)) << "particle " << i;
      ASSERT_NEAR(got.sum_r, want.sum_r, 1e-5 * std::sqrt(support2) * (1 + want.pairs)) << "particle " << i;
      ASSERT_LE(got.worst_r2, 1e-6 * support2) << "particle " << i;
      pairs += want.pairs;
    }
    EXPECT_GT(pairs, 10 * static_cast<size_t>(n)) << "the test should exercise many pairs";
    EXPECT_LT(borderline, n / 50) << "too few particles checked";
  }
};

// One particle's visit: what it adds to its Seen.
template <int D>
PSPH_HD void add_seen(Seen& s, uint32_t j, const Vec<float, D>& rij, float r2, float rho_j) {
  ++s.pairs;
  s.sum_j += j;
  s.sum_rho += static_cast<unsigned long long>(rho_j);
  s.sum_r2 += r2;
  s.sum_r += sqrt(static_cast<double>(norm2(rij)));
  s.worst_r2 = fmax(s.worst_r2, fabs(static_cast<double>(r2) - static_cast<double>(norm2(rij))));
}

}  // namespace porosph::test
