// The GPU's batched neighbour loop (neighbours/batched_neighbour_loop.hpp) on the GPU, against brute
// force on random particles (support/batched_case.hpp): every pair within the support is visited once,
// with its r_ij, r2 and rho_j, whatever the batch size, the reach, the periodic directions and which
// threads of a warp take part.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/cuda/cuda_exec.cuh"
#include "neighbours/batched_neighbour_loop.hpp"
#include "support/batched_case.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using porosph::test::BatchedCase;
using porosph::test::Seen;

namespace {

template <int D, int Batch>
__global__ void visit_kernel(CellGrid<D, float> g, const uint32_t* begin, const uint32_t* key, const Lanes4<float>* xr,
                             uint32_t n, float support2, Candidates which, uint32_t skip_every, Seen* seen) {
  const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  // some threads of each warp take no part, as walls and lost particles do in the sweeps
  if (i >= n || BatchedCase<D>::skipped(i, skip_every)) return;
  Seen s{0, 0, 0, 0, 0, 0};
  for_each_neighbour_within_batched<Batch>(
      g, begin, key[i], xr, xr[i].template head<D>(), support2, i,
      [&](uint32_t j, const Vec<float, D>& rij, float r2, float rho_j) { test::add_seen(s, j, rij, r2, rho_j); },
      which);
  seen[i] = s;
}

template <int D, int Batch>
void check(const bool periodic[3], uint32_t n, unsigned seed, int reach, bool cull, uint32_t skip_every) {
  SCOPED_TRACE(std::to_string(D) + "D, batch " + std::to_string(Batch) + ", reach " + std::to_string(reach) +
               (cull ? ", culled" : ", every adjacent cell") + ", skipping every " + std::to_string(skip_every));
  const BatchedCase<D> c(periodic, n, seed, reach, cull);
  CudaExec exec(0);
  auto key = exec.alloc<uint32_t>(n);
  auto begin = exec.alloc<uint32_t>(c.begin.size());
  auto xr = exec.alloc<Lanes4<float>>(n);
  auto seen_d = exec.alloc<Seen>(n);
  exec.upload(key, c.key.data(), n);
  exec.upload(begin, c.begin.data(), c.begin.size());
  exec.upload(xr, c.xr.data(), n);
  for (Candidates which : {Candidates::fluid_and_walls, Candidates::fluid_only}) {
    std::vector<Seen> seen(n);
    visit_kernel<D, Batch><<<(n + kThreadsPerBlock - 1) / kThreadsPerBlock, kThreadsPerBlock, 0, exec.stream()>>>(
        c.grid, begin.data(), key.data(), xr.data(), n, c.support2, which, skip_every, seen_d.data());
    cuda_check(cudaGetLastError(), "visit_kernel");
    exec.download(seen.data(), seen_d, n);
    c.compare(seen, which, skip_every);
  }
}

template <int D>
void check_all(const bool periodic[3], uint32_t n, unsigned seed) {
  if (!test::device_usable("cuda")) GTEST_SKIP() << "no CUDA GPU";
  for (int reach : {1, 2, 3})
    for (bool cull : {true, false}) check<D, kGpuSweepBatch>(periodic, n, seed, reach, cull, 0);
  check<D, kGpuSweepBatch>(periodic, n, seed, 2, true, 5);  // a fifth of each warp's threads idle
  check<D, 3>(periodic, n, seed, 2, true, 0);               // a batch that fills within a row
  check<D, 1>(periodic, n, seed, 1, true, 3);               // a pair at a time
}

}  // namespace

TEST(BatchedNeighbours, Gpu2DWalls) {
  const bool p[3] = {false, false, false};
  check_all<2>(p, 3000, 11);
}
TEST(BatchedNeighbours, Gpu2DPeriodicX) {
  const bool p[3] = {true, false, false};
  check_all<2>(p, 3000, 12);
}
TEST(BatchedNeighbours, Gpu3DPeriodicXZ) {
  const bool p[3] = {true, false, true};
  check_all<3>(p, 4000, 13);
}
TEST(BatchedNeighbours, Gpu3DWalls) {
  const bool p[3] = {false, false, false};
  check_all<3>(p, 4000, 14);
}
