// The CUDA backend: the same Stepper and functors as the CPU backend, run as kernels. Working
// precision is float (positions stay double, and pairs use cell-relative coordinates).
#include "backends/cuda/cuda_exec.cuh"
#include "backends/stepper_backend.hpp"

namespace porosph {

// The blocks per SM the fluid sweeps are held to (registers = 65536 / (128 threads x blocks), in steps
// of 8), where that measured faster; the others (the 2D one-phase and generic sweeps) are unbounded.
// - The one-phase 3D Verlet sweeps: the fixed term sets at 8, 64 registers and no stack, against 56
//   registers and 16-24 bytes of stack at 9, 1.3 % faster on the dam break and 5 % on a viscous periodic
//   box; the generic sweep without multiphase terms at 9, where 8 (64 registers, 40 bytes of stack) was
//   1.4 % slower (H100, bench/RESULTS.md 2026-12-23). On 2026-12-15, before the sums shrank, 9 won by 13 %.
// - The multiphase sweeps at 8, of either integrator: those of the multiphase set in 2D and 3D, and the
//   generic ones in 3D. In 3D they then fit 64 registers with 180-456 bytes of spills (91-111 unbounded)
//   and still run faster: bench/drainage3d +11 % (symplectic) and +17 % (Verlet) with the set, +21 % and
//   +27 % with the generic sweeps; in 2D the set's fit 62 registers without spills (72-75 unbounded):
//   the two-phase dam break +1.5 % and +6.6 %, the Hysing bubble +2.4 % (H200 and H100, bench/RESULTS.md
//   2026-12-25).
// - The one-phase 3D sweeps of the symplectic step (density, then momentum) at 8: 56-64 registers, no
//   spills but 40 bytes in the generic momentum sweep (64-80 unbounded, and 7 blocks gave the compiler
//   room for 72); +7.0 % on the viscous box, +5.7 % on the dam break, +7.6 % with its generic sweeps
//   (H100, bench/RESULTS.md 2026-12-25).
// (POROSPH_SWEEP_MIN_BLOCKS, POROSPH_MULTIPHASE_MIN_BLOCKS and POROSPH_SPLIT_MIN_BLOCKS: compile
// definitions that set the one-phase Verlet, the multiphase and the one-phase symplectic bounds, to time
// others, bench/README.md)
#ifdef POROSPH_SWEEP_MIN_BLOCKS
constexpr int kFixedSetMinBlocks = POROSPH_SWEEP_MIN_BLOCKS, kGenericMinBlocks = POROSPH_SWEEP_MIN_BLOCKS;
#else
constexpr int kFixedSetMinBlocks = 8, kGenericMinBlocks = 9;
#endif
#ifdef POROSPH_MULTIPHASE_MIN_BLOCKS
constexpr int kMultiphaseMinBlocks = POROSPH_MULTIPHASE_MIN_BLOCKS;
#else
constexpr int kMultiphaseMinBlocks = 8;
#endif
#ifdef POROSPH_SPLIT_MIN_BLOCKS
constexpr int kSplitMinBlocks = POROSPH_SPLIT_MIN_BLOCKS;
#else
constexpr int kSplitMinBlocks = 8;
#endif
constexpr int sweep_min_blocks(int dim, Sums what, TermSet t) {
  if (t == TermSet::multiphase || (t == TermSet::any && dim == 3)) return kMultiphaseMinBlocks;
  if (dim == 2) return 1;
  if (what != Sums::both) return kSplitMinBlocks;
  return t == TermSet::no_multiphase ? kGenericMinBlocks : kFixedSetMinBlocks;
}
template <int D, Sums S, TermSet T>
struct MinBlocksPerSm<FluidPass<D, float, S, T>> {
  static constexpr int value = sweep_min_blocks(D, S, T);
};

bool cuda_backend_compiled() { return true; }

bool cuda_device_available(std::string* why) {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess || count == 0) {
    if (why)
      *why = std::string("no CUDA GPU is usable on this machine (") +
             (e != cudaSuccess ? cudaGetErrorString(e) : "no device found") + "); run with --device cpu";
    return false;
  }
  return true;
}

// Cells of half a support: 33 % faster than cells of one support on the 3D dam break from 1 M to 16 M
// particles and 5 % on the 2D porous channel (H100, bench/RESULTS.md), for 7 bytes per particle more.
constexpr int kCudaReach = 2;

// A loop that this build's sweeps do not have is refused: a timing would otherwise run the default loop
// under the variant's name (neighbours/neighbour_loop.hpp says why they are compiled only on request).
std::unique_ptr<Backend> make_cuda_backend(const PhysicsSetup& setup, int gpu, int reach, SweepOptions sweep) {
  if (reach == 0) reach = kCudaReach;
  // The x-ordered walk where it was faster (neighbours/neighbour_loop.hpp): in 3D.
  if (!sweep.x_order) sweep.x_order = setup.dim == 3;
#ifndef POROSPH_GPU_X_ORDER_SWEEP
  if (*sweep.x_order && setup.dim == 2)
    throw std::invalid_argument(
        "--x-order: this CUDA build's 2D sweeps walk whole rows; build with "
        "-DPOROSPH_GPU_X_ORDER_SWEEP=ON for the x-ordered walk in 2D");
#endif
#ifndef POROSPH_GPU_ROW_MASK_SWEEP
  if (sweep.row_masks)
    throw std::invalid_argument(
        "--row-masks: this CUDA build's sweeps test candidates one by one; build with "
        "-DPOROSPH_GPU_ROW_MASK_SWEEP=ON for the row masks");
#endif
  auto exec = std::make_unique<CudaExec>(gpu);
  cudaDeviceProp prop{};
  cuda_check(cudaGetDeviceProperties(&prop, gpu), "cudaGetDeviceProperties");
  const std::string desc =
      std::string("cuda (") + prop.name + ", float" + (*sweep.x_order ? ", cells in x order" : "") + ")";
  using R = float;
  if (setup.dim == 2)
    return std::make_unique<StepperBackend<2, R, CudaExec>>(std::move(exec), setup, desc, reach, true, sweep);
  if (setup.dim == 3)
    return std::make_unique<StepperBackend<3, R, CudaExec>>(std::move(exec), setup, desc, reach, true, sweep);
  throw std::invalid_argument("dimension must be 2 or 3");
}

}  // namespace porosph
