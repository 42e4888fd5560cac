// Cell-list neighbour search (cell keys, counting sort, 3^D cell sweep) against brute force on random
// particles, with and without periodic directions.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "backends/cpu/omp_exec.hpp"
#include "neighbours/neighbour_loop.hpp"
#include "sph/cell_keys.hpp"
#include "sph/make_params.hpp"

using namespace porosph;

namespace {

// h = 0.013 over the box lo..hi, periodic where asked.
PhysicsSetup box_setup(int dim, const double lo[3], const double hi[3], const bool periodic[3]) {
  PhysicsSetup s;
  s.dim = dim;
  s.dp = 0.01;
  s.h = 0.013;
  for (int d = 0; d < dim; ++d) {
    s.domain_min[d] = lo[d];
    s.domain_max[d] = hi[d];
    s.periodic[d] = periodic[d];
  }
  return s;
}

// What the key pass sees of the particles.
template <int D>
ParticleView<D, double> binning_view(const CellGrid<D, double>& grid, std::vector<double> (&pos)[D],
                                     std::vector<Lanes4<double>>& xr, std::vector<uint32_t>& key,
                                     std::vector<uint32_t>& tag) {
  ParticleView<D, double> v{};
  v.n = static_cast<uint32_t>(key.size());
  for (int d = 0; d < D; ++d) v.pos[d] = pos[d].data();
  v.xr = xr.data();
  v.key = key.data();
  v.tag = tag.data();
  v.grid = grid;
  return v;
}

// Brute force: every j != i within the support of particle i, through the nearest periodic image.
template <int D>
std::set<uint32_t> pairs_within(const std::vector<double> (&pos)[D], uint32_t i, const bool periodic[3],
                                const double lo[3], const double hi[3], double support2) {
  std::set<uint32_t> within;
  for (uint32_t j = 0; j < pos[0].size(); ++j) {
    if (j == i) continue;
    double r2 = 0;
    for (int d = 0; d < D; ++d) {
      double dx = pos[d][i] - pos[d][j];
      if (periodic[d]) {
        const double L = hi[d] - lo[d];
        dx -= L * std::round(dx / L);
      }
      r2 += dx * dx;
    }
    if (r2 < support2) within.insert(j);
  }
  return within;
}

// Bins every particle from scratch: wrapped positions, keys and rel (CellGrid::cell_relative).
template <int D>
void bin_all(const CellGrid<D, double>& grid, std::vector<double> (&pos)[D], const std::vector<uint32_t>& tag,
             std::vector<uint32_t>& key, std::vector<Lanes4<double>>& xr) {
  for (uint32_t i = 0; i < key.size(); ++i) {
    double x[D], r[D];
    for (int d = 0; d < D; ++d) x[d] = pos[d][i];
    bin_point(grid, x, Tag::is_wall(tag[i]), key[i], r);
    for (int d = 0; d < D; ++d) {
      pos[d][i] = x[d];
      xr[i].c[d] = r[d];
    }
  }
}

template <int D>
void check_against_brute_force(const bool periodic[3], uint32_t n, unsigned seed, int reach, bool cell_relative,
                               bool row_sweep, bool x_order = false) {
  SCOPED_TRACE("reach " + std::to_string(reach) + (cell_relative ? ", cell-relative" : ", origin-relative") +
               (row_sweep ? ", by rows" : ", cell by cell") + (x_order ? ", in x order" : ""));
  const double lo[3] = {-0.1, 0.2, 0.0}, hi[3] = {0.137, 0.31, 0.09};
  const PhysicsSetup s = box_setup(D, lo, hi, periodic);
  const auto grid = make_grid<D, double>(s, reach, cell_relative, SweepOptions{row_sweep, true, true, x_order});
  ASSERT_EQ(grid.x_bits > 0, x_order && cell_relative);
  std::mt19937 rng(seed);
  std::vector<double> pos[D];
  std::vector<Lanes4<double>> xr(n);
  std::uniform_real_distribution<double> u01(0, 1);
  for (int d = 0; d < D; ++d) {
    // a few particles sit outside the periodic box: the key pass must wrap them
    for (uint32_t i = 0; i < n; ++i)
      pos[d].push_back(lo[d] + (hi[d] - lo[d]) * (periodic[d] ? 1.2 * u01(rng) - 0.1 : u01(rng)));
  }
  std::vector<uint32_t> key(n), perm(n), begin(grid.key_count() + 1), tag(n);
  // a third of the particles are walls: they sort into the second key block
  for (uint32_t i = 0; i < n; ++i) tag[i] = Tag::make(u01(rng) < 0.33 ? Kind::wall : Kind::fluid, 0, 0);
  const ParticleView<D, double> v = binning_view(grid, pos, xr, key, tag);
  // Bin from scratch; in cell-relative mode, also move every particle by up to two cells and re-bin, which
  // must agree with binning the moved positions from scratch.
  bin_all(grid, pos, tag, key, xr);
  OmpExec exec(2);
  if (cell_relative) {
    std::uniform_real_distribution<double> jump(-2.0, 2.0);
    for (uint32_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) {
        const double dx = jump(rng) * grid.cell_size[d] * (periodic[d] ? 1.0 : 0.0);
        pos[d][i] += dx;
        xr[i].c[d] += dx;
      }
    exec.for_each(n, CellKeyFunctor<D, double>{v});
    for (uint32_t i = 0; i < n; ++i) {
      double x[D], r[D];
      uint32_t k;
      for (int d = 0; d < D; ++d) x[d] = pos[d][i];
      bin_point(grid, x, Tag::is_wall(tag[i]), k, r);
      ASSERT_EQ(key[i], k) << "rebinned particle " << i;
      for (int d = 0; d < D; ++d) {
        ASSERT_NEAR(xr[i].c[d], r[d], 1e-12 * grid.cell_size[d]);
        pos[d][i] = x[d];
      }
    }
  } else {
    exec.for_each(n, CellKeyFunctor<D, double>{v});
  }
  for (uint32_t i = 0; i < n; ++i) ASSERT_LT(key[i], grid.lost_key()) << "particle " << i << " lost";
  if (grid.x_bits)
    for (uint32_t i = 0; i < n; ++i) key[i] = grid.x_ordered_key(key[i], xr[i].c[0]);
  exec.sort_cells(n, grid.key_count(), key.data(), perm.data(), begin.data(), nullptr, nullptr, grid.x_bits);
  ASSERT_EQ(begin[grid.key_count()], n);
  ASSERT_TRUE(std::is_sorted(key.begin(), key.end()));
  // reorder positions like the stepper does
  for (int d = 0; d < D; ++d) {
    std::vector<double> a(n);
    for (uint32_t i = 0; i < n; ++i) a[i] = pos[d][perm[i]];
    pos[d] = a;
  }
  {
    std::vector<Lanes4<double>> a(n);
    for (uint32_t i = 0; i < n; ++i) a[i] = xr[perm[i]];
    xr = a;
  }
  {
    std::vector<uint32_t> t(n);
    for (uint32_t i = 0; i < n; ++i) t[i] = tag[perm[i]];
    tag = t;
  }
  // fluid first, then walls; in x order within each cell, to within the quantisation of the sort key
  for (uint32_t i = 1; i < n; ++i) {
    ASSERT_FALSE(Tag::is_wall(tag[i - 1]) && Tag::is_fluid(tag[i]));
    if (grid.x_bits && key[i] == key[i - 1]) {
      ASSERT_GE(xr[i].c[0], xr[i - 1].c[0] - grid.x_slack) << "particle " << i;
    }
  }

  const double support2 = 4 * s.h * s.h;
  size_t pairs = 0, candidates_all = 0, candidates_reachable = 0, candidates_ordered = 0, candidates_rows = 0,
         masked_pairs = 0;
  // j, r2 and r_ij of each pair a loop visits, in turn
  using Pair = std::array<double, D + 2>;
  const auto record = [](std::vector<Pair>& into) {
    return [&into](uint32_t j, const Vec<double, D>& rij, double r2, double) {
      Pair pair{static_cast<double>(j), r2};
      for (int d = 0; d < D; ++d) pair[d + 2] = rij[d];
      into.push_back(pair);
    };
  };
  for (uint32_t i = 0; i < n; ++i) {
    Vec<double, D> rel;  // as the sweeps see particle i: relative to its cell, or to the domain's origin
    for (int d = 0; d < D; ++d) rel[d] = xr[i].c[d];
    const std::set<uint32_t> brute = pairs_within(pos, i, periodic, lo, hi, support2);
    // every adjacent cell (radius2 < 0), and only those within the support of particle i
    for (double radius2 : {-1.0, support2})
      for (Candidates which : {Candidates::fluid_and_walls, Candidates::fluid_only}) {
        std::set<uint32_t> found;
        for_each_neighbour(
            grid, begin.data(), key[i], rel, radius2,
            [&](uint32_t j, const Vec<double, D>& shift) {
              (radius2 < 0 ? candidates_all : candidates_reachable) += 1;
              if (radius2 >= 0 && which == Candidates::fluid_and_walls) ++candidates_rows;
              if (j == i) return;
              double r2 = 0;
              for (int d = 0; d < D; ++d) {
                const double dx = xr[i].c[d] - xr[j].c[d] + shift[d];
                r2 += dx * dx;
              }
              if (r2 < support2) {
                EXPECT_TRUE(found.insert(j).second) << "neighbour " << j << " of " << i << " visited twice";
              }
            },
            which);
        std::set<uint32_t> expected;
        for (uint32_t j : brute)
          if (which == Candidates::fluid_and_walls || Tag::is_fluid(tag[j])) expected.insert(j);
        EXPECT_EQ(found, expected) << "particle " << i << (which == Candidates::fluid_only ? ", fluid only" : "")
                                   << (radius2 < 0 ? ", all adjacent cells" : ", reachable cells");
      }
    // the walk in x order and the pair loop that uses it
    for (Candidates which : {Candidates::fluid_and_walls, Candidates::fluid_only}) {
      if (!grid.x_bits) break;
      std::set<uint32_t> expected, walked, within;
      for (uint32_t j : brute)
        if (which == Candidates::fluid_and_walls || Tag::is_fluid(tag[j])) expected.insert(j);
      for_each_x_ordered_candidate(grid, begin.data(), grid.cell_of_sort_key(key[i]), xr.data(), rel, support2,
                                   static_cast<int>(which),
                                   [&](uint32_t j, const Lanes4<double>& xj, const Vec<double, D>& at) {
                                     if (which == Candidates::fluid_and_walls) ++candidates_ordered;
                                     double r2 = 0;
                                     for (int d = 0; d < D; ++d) r2 += (at[d] - xj.c[d]) * (at[d] - xj.c[d]);
                                     if (j != i && r2 < support2) {
                                       EXPECT_TRUE(walked.insert(j).second) << "neighbour " << j << " twice";
                                     }
                                   });
      for_each_neighbour_within(
          grid, begin.data(), key[i], xr.data(), rel, support2, i,
          [&](uint32_t j, const Vec<double, D>&, double, double) { within.insert(j); }, which);
      // the walk cell by cell and candidate by candidate (ByCell): the same candidates in the same order,
      // each seen from the same point
      std::vector<double> by_cell, by_candidate;
      const auto trace = [](std::vector<double>& into) {
        return [&into](uint32_t j, const Lanes4<double>&, const Vec<double, D>& at) {
          into.push_back(j);
          for (int d = 0; d < D; ++d) into.push_back(at[d]);
        };
      };
      const uint32_t own = grid.cell_of_sort_key(key[i]);
      const int blocks = static_cast<int>(which);
      for_each_x_ordered_candidate<true>(grid, begin.data(), own, xr.data(), rel, support2, blocks, trace(by_cell));
      for_each_x_ordered_candidate<false>(grid, begin.data(), own, xr.data(), rel, support2, blocks,
                                          trace(by_candidate));
      EXPECT_EQ(by_cell, by_candidate) << "particle " << i << ", walk in x order cell by cell";
      EXPECT_FALSE(by_cell.empty());
      EXPECT_EQ(walked, expected) << "particle " << i << ", walk in x order";
      EXPECT_EQ(within, expected) << "particle " << i << ", pair loop in x order";
    }
    // the row masks: the pairs of the plain loop, in its order, with the same r_ij
    if (cell_relative && row_sweep && !grid.x_bits) {
      auto masked = grid;
      masked.row_masks = true;
      for (Candidates which : {Candidates::fluid_and_walls, Candidates::fluid_only}) {
        std::vector<Pair> plain, by_masks;
        for_each_neighbour_within(grid, begin.data(), key[i], xr.data(), rel, support2, i, record(plain), which);
        for_each_neighbour_within(masked, begin.data(), key[i], xr.data(), rel, support2, i, record(by_masks), which);
        EXPECT_EQ(by_masks, plain) << "particle " << i << ", row masks";
        if (which == Candidates::fluid_and_walls) masked_pairs += by_masks.size();
      }
    }
    // EveryParticle (the fixed-set sweeps): the pairs of the loop that skips i, in its order, and i itself
    // once, at r_ij = 0 exactly, so that its pair terms add exactly zero
    {
      std::vector<Pair> skipping, every;
      for_each_neighbour_within(grid, begin.data(), key[i], xr.data(), rel, support2, i, record(skipping));
      for_each_neighbour_within(grid, begin.data(), key[i], xr.data(), rel, support2, EveryParticle{}, record(every));
      const auto own = std::find_if(every.begin(), every.end(), [&](const auto& pair) { return pair[0] == i; });
      ASSERT_NE(own, every.end()) << "particle " << i << " not visited with EveryParticle";
      for (int k = 1; k < D + 2; ++k) EXPECT_EQ((*own)[k], 0.0) << "particle " << i << " sees itself off r = 0";
      every.erase(own);
      EXPECT_EQ(every, skipping) << "particle " << i << ", EveryParticle";
    }
    pairs += brute.size();
  }
  if (cell_relative && row_sweep && !grid.x_bits) {
    EXPECT_GT(masked_pairs, n) << "the row masks were not exercised";
  }
  EXPECT_GT(pairs, n) << "the test should exercise many pairs";
  // The candidates in cells beyond reach are skipped: in 3D a quarter (reach 1) to a third (reach 2) of
  // them, in 2D a tenth (the corner cells only).
  EXPECT_LT(static_cast<double>(candidates_reachable), (D == 3 ? 0.85 : 0.95) * static_cast<double>(candidates_all));
  // The x-ordered walk stops past each row's reach: 16-38 % fewer candidates than the reachable cells
  // hold (random particles, reach 1-3, 2D and 3D).
  if (grid.x_bits) {
    EXPECT_LT(static_cast<double>(candidates_ordered), 0.9 * static_cast<double>(candidates_rows));
  }
}

// Every sweep: cells of one or half a support; positions relative to their cell (the GPU's storage), swept
// by rows or cell by cell, or relative to the domain origin (the CPU's), swept by rows.
template <int D>
void check_all_sweeps(const bool periodic[3], uint32_t n, unsigned seed) {
  for (int reach : {1, 2, 3}) {
    check_against_brute_force<D>(periodic, n, seed, reach, true, true);
    check_against_brute_force<D>(periodic, n, seed, reach, true, true, true);
    check_against_brute_force<D>(periodic, n, seed, reach, true, false);
    check_against_brute_force<D>(periodic, n, seed, reach, false, true);
  }
}

}  // namespace

TEST(Neighbours, BruteForce2DWalls) {
  const bool p[3] = {false, false, false};
  check_all_sweeps<2>(p, 600, 1);
}
TEST(Neighbours, BruteForce2DPeriodicX) {
  const bool p[3] = {true, false, false};
  check_all_sweeps<2>(p, 600, 2);
}
TEST(Neighbours, BruteForce2DPeriodicXY) {
  const bool p[3] = {true, true, false};
  check_all_sweeps<2>(p, 600, 3);
}
TEST(Neighbours, BruteForce3DPeriodicXZ) {
  const bool p[3] = {true, false, true};
  check_all_sweeps<3>(p, 1500, 4);
}
TEST(Neighbours, BruteForce3DAllPeriodic) {
  const bool p[3] = {true, true, true};
  check_all_sweeps<3>(p, 1500, 5);
}

TEST(Neighbours, PeriodicLengthBelowThreeSupportsIsRefused) {
  PhysicsSetup s;
  s.dim = 2;
  s.h = 1.0;
  s.domain_max[0] = 5.9;  // < 3 cells of 2h at reach 1
  s.domain_max[1] = 10;
  s.periodic[0] = true;
  EXPECT_THROW((make_grid<2, double>(s)), std::invalid_argument);
  // cells of half a support: five of them (2.5 supports) are enough
  s.domain_max[0] = 5.1;
  EXPECT_NO_THROW((make_grid<2, double>(s, 2)));
  s.domain_max[0] = 4.9;
  try {
    make_grid<2, double>(s, 2);
    ADD_FAILURE() << "a periodic length of 4.9 < 5 cells of h was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("5 neighbour cells"), std::string::npos) << e.what();
  }
}

namespace {

// With a skin (CellGrid::skin) particles keep the cells of their last sort while they drift up to half
// the skin out of them: every sweep must still find every pair within the support, with the cull on.
// The same drift without a skin loses pairs, which shows that the particles have left their cells' reach.
template <int D>
void check_drifted_pairs(const bool periodic[3], uint32_t n, unsigned seed, int reach, bool cell_relative) {
  SCOPED_TRACE("reach " + std::to_string(reach) + (cell_relative ? ", cell-relative" : ", origin-relative"));
  const double lo[3] = {-0.1, 0.2, 0.0}, hi[3] = {0.137, 0.31, 0.12};
  PhysicsSetup s = box_setup(D, lo, hi, periodic);
  s.skin = 0.25;
  const double support = 2 * s.h, half_skin = 0.5 * s.skin * support;
  for (bool with_skin : {true, false}) {
    PhysicsSetup setup = s;
    if (!with_skin) setup.skin = 0;
    const auto grid = make_grid<D, double>(setup, reach, cell_relative);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0, 1);
    std::vector<double> pos[D];
    for (int d = 0; d < D; ++d)
      for (uint32_t i = 0; i < n; ++i) pos[d].push_back(lo[d] + (hi[d] - lo[d]) * u01(rng));
    std::vector<Lanes4<double>> xr(n);
    std::vector<uint32_t> key(n), perm(n), begin(grid.key_count() + 1), tag(n, Tag::make(Kind::fluid, 0, 0));
    bin_all(grid, pos, tag, key, xr);
    OmpExec exec(2);
    exec.sort_cells(n, grid.key_count(), key.data(), perm.data(), begin.data(), nullptr, nullptr, 0);
    std::vector<double> moved[D];
    std::vector<Lanes4<double>> sorted(n);
    std::uniform_real_distribution<double> normal_ish(-1, 1);
    for (uint32_t i = 0; i < n; ++i) {
      // a drift of up to half the skin in a random direction, as a step's integration leaves it; every
      // third particle just inside half the skin beyond one face of its cell
      double step[D], norm = 0;
      for (int d = 0; d < D; ++d) {
        step[d] = normal_ish(rng);
        norm += step[d] * step[d];
      }
      const double length = half_skin * u01(rng) / std::sqrt(norm);
      for (int d = 0; d < D; ++d) step[d] *= length;
      if (i % 3 == 0) {
        int c[D];
        grid.cell_of_key(grid.cell_of_sort_key(key[i]), c);
        const int a = static_cast<int>(i / 3 % D);
        const double in_cell = pos[a][perm[i]] - grid.cell_origin(c[a], a);
        const double target = u01(rng) < 0.5 ? -0.999 * half_skin : grid.cell_size[a] + 0.999 * half_skin;
        for (int d = 0; d < D; ++d) step[d] = d == a ? target - in_cell : 0.0;
      }
      sorted[i] = xr[perm[i]];
      for (int d = 0; d < D; ++d) {
        moved[d].push_back(pos[d][perm[i]] + step[d]);
        sorted[i].c[d] += step[d];
      }
    }
    const CellKeyFunctor<D, double> bin{binning_view(grid, moved, sorted, key, tag)};
    double drift_max = 0;
    for (uint32_t i = 0; i < n; ++i) {
      const double drift = bin.drift(i);
      ASSERT_LE(drift, half_skin * (1 + 1e-6)) << "particle " << i;
      drift_max = std::max(drift_max, drift);
    }
    EXPECT_GT(drift_max, 0.99 * half_skin);
    size_t pairs = 0, missed = 0;
    const double support2 = support * support;
    for (uint32_t i = 0; i < n; ++i) {
      Vec<double, D> rel;
      for (int d = 0; d < D; ++d) rel[d] = sorted[i].c[d];
      const std::set<uint32_t> brute = pairs_within(moved, i, periodic, lo, hi, support2);
      std::set<uint32_t> found;
      for_each_neighbour_within(
          grid, begin.data(), key[i], sorted.data(), rel, support2, i,
          [&](uint32_t j, const Vec<double, D>&, double, double) { EXPECT_TRUE(found.insert(j).second); });
      pairs += brute.size();
      if (with_skin) {
        EXPECT_EQ(found, brute) << "particle " << i;
      } else {
        for (uint32_t j : brute) missed += !found.count(j);
      }
    }
    EXPECT_GT(pairs, 10 * n);
    if (!with_skin) {
      EXPECT_GT(missed, 0u) << "the drift should take some pairs out of reach of cells without a skin";
    }
  }
}

}  // namespace

TEST(Neighbours, SkinKeepsThePairsOfDriftedParticles) {
  const bool none[3] = {false, false, false}, all[3] = {true, true, true}, x[3] = {true, false, false};
  for (int reach : {1, 2, 3})
    for (bool cell_relative : {true, false}) {
      check_drifted_pairs<2>(none, 600, 11, reach, cell_relative);
      check_drifted_pairs<2>(x, 600, 12, reach, cell_relative);
      check_drifted_pairs<3>(all, 1200, 13, reach, cell_relative);
      check_drifted_pairs<3>(x, 1200, 14, reach, cell_relative);
    }
}

TEST(Neighbours, SkinTurnsOffTheWalksThatAssumeParticlesInTheirCells) {
  PhysicsSetup s;
  s.dim = 3;
  s.h = 0.013;
  s.domain_max[0] = s.domain_max[1] = s.domain_max[2] = 0.3;
  s.skin = 0.1;
  const auto g = make_grid<3, float>(s, 2, true, SweepOptions{true, true, true, true, true});
  EXPECT_EQ(g.x_bits, 0);
  EXPECT_FALSE(g.row_masks);
  EXPECT_FLOAT_EQ(g.skin, 0.1f * 0.026f);
  EXPECT_DOUBLE_EQ(g.cell_size[0], 0.026 * 1.1 / 2);
}
