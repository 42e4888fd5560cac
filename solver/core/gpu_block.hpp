#pragma once
// Threads per block of every per-particle GPU kernel (backends/cuda), which the sweeps' shared-memory
// batches (neighbours/batched_neighbour_loop.hpp) are sized by.
namespace porosph {

constexpr int kGpuBlockThreads = 128;

}  // namespace porosph
