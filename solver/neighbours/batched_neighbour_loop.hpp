#pragma once
// The GPU's form of for_each_neighbour_within (neighbour_loop.hpp): the same neighbours given to the same
// visit, but a warp's threads first test their candidates and keep the accepted ones in shared memory, and
// call visit on them together. In the plain loop a thread tests a candidate and runs the pair sums at once,
// so the sums run whenever any of the warp's 32 threads accepted its candidate, with only the accepting
// threads busy (about 40 % of the candidates are accepted in 3D); here each thread holds up to Batch
// accepted pairs and the warp runs the sums in rounds that keep most threads busy. A thread's pairs come
// in an order fixed by the particles alone (not the plain loop's), so runs repeat bit for bit.
//
// Every loop's trip count is the same for all threads of the warp (culled or missing rows are empty
// ranges, a range lasts while any thread has candidates in it): the votes that decide the rounds need
// the whole warp at one point.
#include "core/gpu_block.hpp"
#include "neighbours/neighbour_loop.hpp"

// Whether the CUDA backend's fluid and wall sweeps use it (CMake option POROSPH_GPU_BATCHED_SWEEP). Off
// until it has been timed against the plain loop on an H100 (bench/README.md); the GPU unit test
// (tests/unit/test_batched_neighbours.cu) checks it against brute force either way.
#ifndef POROSPH_GPU_BATCHED_SWEEP
#define POROSPH_GPU_BATCHED_SWEEP 0
#endif

namespace porosph {

// Accepted pairs a GPU thread holds before its warp runs their sums.
#ifndef POROSPH_SWEEP_BATCH
#define POROSPH_SWEEP_BATCH 8
#endif
constexpr int kGpuSweepBatch = POROSPH_SWEEP_BATCH;

// Candidates tested in chunks without votes (1) or with two votes each (0): a variant to time.
#ifndef POROSPH_SWEEP_CHUNKED
#define POROSPH_SWEEP_CHUNKED 0
#endif

}  // namespace porosph

#if defined(__CUDACC__)

namespace porosph {

// The threads of one warp active at this call (those of particles that have sums to do) must call it
// together; visit(j, rij, r2, rho_j) as for_each_neighbour_within. Always by rows (CellGrid::row_sweep is
// not consulted); CellGrid::cull is.
template <int Batch, int D, class Self, class Visit>
__device__ __forceinline__ void for_each_neighbour_within_batched(const CellGrid<D, float>& g,
                                                                  const uint32_t* cell_begin, uint32_t own_sort_key,
                                                                  const Lanes4<float>* xr, const Vec<float, D>& ri,
                                                                  float support2, Self self, Visit&& visit,
                                                                  Candidates which) {
#if defined(__CUDA_ARCH__)
  using V = Vec<float, D>;
  // slot k of this thread: r_ij, and j's bits (3D) or rho_j and j's bits (2D)
  __shared__ float4 slots[Batch * kGpuBlockThreads];
  float4* const mine = slots + threadIdx.x;
  const unsigned lanes = __activemask();
  const int busy = (3 * __popc(lanes) + 3) / 4;
  int count = 0;
  // Rounds in which every thread that holds a pair sums its last one, while one of them is full or at least
  // three quarters of the warp hold one (all pairs when finishing): each round keeps most threads busy,
  // and a thread's sums still come in an order fixed by the particles alone.
  const auto drain = [&](bool finish) {
    for (;;) {
      const unsigned holding = __ballot_sync(lanes, count > 0);
      if (!holding || (!finish && __popc(holding) < busy && !__any_sync(lanes, count == Batch))) break;
      if (count > 0) {
        --count;
        const float4 e = mine[count * kGpuBlockThreads];
        const uint32_t j = __float_as_uint(e.w);
        V rij;
        rij[0] = e.x;
        rij[1] = e.y;
        if constexpr (D == 3) rij[2] = e.z;
        visit(j, rij, norm2(rij), D == 3 ? __ldg(&xr[j].c[3]) : e.z);
      }
    }
  };

  const uint32_t own_key = g.cell_of_sort_key(own_sort_key);
  Reachable<D, float> reach{ri, g.cull ? Reachable<D, float>::limit_for(support2) : -1.0f};
  reach.widen_for_skin(g);
  const int nx = g.ncell[0], ny = g.ncell[1], nz = D == 3 ? g.ncell[D - 1] : 1;
  const int R = g.reach, side = 2 * R + 1, runs = g.periodic(0) ? 3 : 1, blocks = static_cast<int>(which);
  // One index q over the ranges (row, x-run, fluid or wall block), each set up afresh from q: what stays
  // live across the pair sums of a round is only the range being swept, which keeps registers for them.
  const int ranges = (D == 3 ? side * side : side) * runs * blocks;
  for (int q = 0; q < ranges; ++q) {
    const int block = q % blocks, run = (q / blocks) % runs, row_index = q / (blocks * runs);
    const int dy = row_index % side - R, dz = D == 3 ? row_index / side - R : 0;
    int own[D];
    g.cell_of_key(own_key, own);
    const int cx = own[0];
    int y = own[1] + dy, z = D == 3 ? own[D - 1] + dz : 0;
    const float gz = D == 3 ? cell_gap(dz, reach.at[D - 1], g.cell_size_r[D - 1]) : 0.0f;
    const float gy = cell_gap(dy, reach.at[1], g.cell_size_r[1]);
    const float across2 = gz * gz + gy * gy;
    bool ok =
        wrap_cell(y, ny, g.periodic(1)) && (D == 2 || wrap_cell(z, nz, g.periodic(D - 1))) && !reach.beyond(across2);
    int lo = -R, hi = R, xa = 0, xb = -1, dx = 0;
    if (ok) {
      trim_reachable_x(g, reach, across2, lo, hi);
      ok = x_run(g, cx, lo, hi, runs == 1 ? 1 : run, xa, xb, dx);
    }
    uint32_t j = 0, end = 0, bound = 0, k = 0;
    if (ok) {
      k = static_cast<uint32_t>(nx) *
              (static_cast<uint32_t>(y) + static_cast<uint32_t>(ny) * static_cast<uint32_t>(z)) +
          static_cast<uint32_t>(xa) + static_cast<uint32_t>(block) * g.total_cells;
      j = __ldg(cell_begin + k);
      end = __ldg(cell_begin + k + static_cast<uint32_t>(xb - xa) + 1);
      bound = __ldg(cell_begin + k + 1);
    }
    V at = ri;  // the particle as seen from the cell being swept: r_ij = at - x_j
    at[0] += cell_shift(g, 0, dx, 0);
    at[1] += cell_shift(g, 1, dy, 0);
    if constexpr (D == 3) at[D - 1] += cell_shift(g, D - 1, dz, 0);
    // The next candidate of this thread's range: into the next non-empty cell of the run where j has
    // left the current one, then the distance test.
    const auto test = [&] {
      while (j >= bound) {
        ++dx;
        ++k;
        at[0] = ri[0] + cell_shift(g, 0, dx, 0);
        bound = __ldg(cell_begin + k + 1);
      }
      if (is_other(j, self)) {
        const Lanes4<float> xj = read_only(xr + j);
        V rij;
        for (int d = 0; d < D; ++d) rij[d] = at[d] - xj.c[d];
        if (norm2(rij) < support2) {
          mine[count * kGpuBlockThreads] =
              make_float4(rij[0], rij[1], D == 3 ? rij[D - 1] : xj.c[3], __uint_as_float(j));
          ++count;
        }
      }
      ++j;
    };
#if POROSPH_SWEEP_CHUNKED
    // In chunks that the fullest thread has room for: two reductions per chunk instead of two votes per
    // candidate.
    for (;;) {
      const unsigned steps = __reduce_max_sync(lanes, j < end ? end - j : 0u);
      if (steps == 0) break;
      const unsigned room = static_cast<unsigned>(Batch) - __reduce_max_sync(lanes, static_cast<unsigned>(count));
      const unsigned chunk = steps < room ? steps : room;
      for (unsigned s = 0; s < chunk; ++s)
        if (j < end) test();
      if (__any_sync(lanes, count == Batch)) drain(false);
    }
#else
    for (;;) {
      if (__any_sync(lanes, count == Batch)) drain(false);
      const bool more = j < end;
      if (!__any_sync(lanes, more)) break;
      if (more) test();
    }
#endif
  }
  drain(true);
#endif
}

}  // namespace porosph

#endif

namespace porosph {

// The neighbour loop of the fluid sweeps and the wall pass: the batched one in the CUDA backend's device
// code when POROSPH_GPU_BATCHED_SWEEP is on, for_each_neighbour_within everywhere else.
template <int D, class Real, class Self, class Visit>
PSPH_HD void for_each_sweep_neighbour(const CellGrid<D, Real>& g, const uint32_t* cell_begin, uint32_t own_sort_key,
                                      const Lanes4<Real>* xr, const Vec<Real, D>& ri, Real support2, Self self,
                                      Visit&& visit, Candidates which) {
#if PSPH_DEVICE_CODE && POROSPH_GPU_BATCHED_SWEEP
  for_each_neighbour_within_batched<kGpuSweepBatch>(g, cell_begin, own_sort_key, xr, ri, support2, self, visit, which);
#else
  for_each_neighbour_within(g, cell_begin, own_sort_key, xr, ri, support2, self, visit, which);
#endif
}

}  // namespace porosph
