// The batched neighbour loop of the GPU (neighbours/batched_neighbour_loop.hpp) run on the host, each
// warp's threads as std::threads meeting at its votes (support/emulated_warp.hpp), against brute force:
// the loop's logic (every pair once, votes that every thread reaches, batches and rounds) checked on
// every machine; tests/unit/test_batched_neighbours.cu runs the same checks on a GPU.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/emulated_warp.hpp"
// (the emulation first: the PoroSPH headers then compile their device paths)
#include "neighbours/batched_neighbour_loop.hpp"
#include "support/batched_case.hpp"

using namespace porosph;
using porosph::test::BatchedCase;
using porosph::test::Seen;

namespace {

template <int D, int Batch>
void check(const bool periodic[3], uint32_t n, unsigned seed, int reach, bool cull, uint32_t skip_every) {
  SCOPED_TRACE(std::to_string(D) + "D, batch " + std::to_string(Batch) + ", reach " + std::to_string(reach) +
               (cull ? ", culled" : ", every adjacent cell") + ", skipping every " + std::to_string(skip_every));
  const BatchedCase<D> c(periodic, n, seed, reach, cull);
  for (Candidates which : {Candidates::fluid_and_walls, Candidates::fluid_only}) {
    std::vector<Seen> seen(n);
    for (uint32_t first = 0; first < n; first += 32) {
      unsigned mask = 0;
      for (uint32_t lane = 0; lane < 32; ++lane)
        if (first + lane < n && !c.skipped(first + lane, skip_every)) mask |= 1u << lane;
      if (!mask) continue;
      emulated::run_warp(mask, [&](unsigned lane) {
        const uint32_t i = first + lane;
        Seen s{0, 0, 0, 0, 0, 0};
        for_each_neighbour_within_batched<Batch>(
            c.grid, c.begin.data(), c.key[i], c.xr.data(), c.xr[i].template head<D>(), c.support2, i,
            [&](uint32_t j, const Vec<float, D>& rij, float r2, float rho_j) { test::add_seen(s, j, rij, r2, rho_j); },
            which);
        seen[i] = s;
      });
    }
    c.compare(seen, which, skip_every);
  }
}

}  // namespace

TEST(BatchedNeighboursEmulated, TwoDimensions) {
  const bool walls[3] = {false, false, false}, px[3] = {true, false, false};
  check<2, kGpuSweepBatch>(walls, 1200, 21, 2, true, 0);
  check<2, kGpuSweepBatch>(px, 1200, 22, 1, false, 5);
  check<2, 3>(px, 1200, 23, 3, true, 0);
}

TEST(BatchedNeighboursEmulated, ThreeDimensions) {
  const bool walls[3] = {false, false, false}, pxz[3] = {true, false, true}, all[3] = {true, true, true};
  check<3, kGpuSweepBatch>(pxz, 1200, 24, 2, true, 0);
  check<3, kGpuSweepBatch>(all, 1200, 25, 3, false, 7);
  check<3, 3>(walls, 1200, 26, 1, true, 3);
  check<3, 1>(pxz, 1200, 27, 2, true, 0);
}
