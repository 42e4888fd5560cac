// The CPU backend: the shared Stepper on OpenMP, in double precision.
#include <utility>

#include "backends/cpu/omp_stepper.hpp"

namespace porosph {

// Cells of half a support: a third fewer candidate pairs than cells of one support. Positions relative
// to the domain origin (double): rows of cells are swept as one index range.
constexpr int kReach = 2;

// The CUDA backend's storage, precision and cells (float, cell-relative positions, cells of half a
// support) on the CPU: the GPU code path, run where CI can test it.
std::unique_ptr<Backend> make_cpu_float_backend(const PhysicsSetup& setup, int threads, int reach, SweepOptions sweep) {
  if (reach == 0) reach = kReach;
  auto exec = std::make_unique<OmpExec>(threads);
  const std::string desc = "cpu-float (OpenMP, " + std::to_string(exec->threads()) + " threads, float, GPU storage)";
  if (setup.dim == 2) return OmpStepper<2, float>::make(std::move(exec), setup, desc, reach, true, sweep);
  if (setup.dim == 3) return OmpStepper<3, float>::make(std::move(exec), setup, desc, reach, true, sweep);
  throw std::invalid_argument("dimension must be 2 or 3");
}

std::unique_ptr<Backend> make_cpu_backend(const PhysicsSetup& setup, int threads, int reach, SweepOptions sweep) {
  if (reach == 0) reach = kReach;
  auto exec = std::make_unique<OmpExec>(threads);
  const std::string desc = "cpu (OpenMP, " + std::to_string(exec->threads()) + " threads, double)";
  if (setup.dim == 2) {
    // In 2D only corner cells can be skipped (11-17 % of the candidates), and the per-row tests cost this
    // sweep more than that: 3-4 % on each 2D benchmark (bench/RESULTS.md). 3D gains from culling.
    sweep.cull = false;
    return OmpStepper<2, double>::make(std::move(exec), setup, desc, reach, false, sweep);
  }
  if (setup.dim == 3) return OmpStepper<3, double>::make(std::move(exec), setup, desc, reach, false, sweep);
  throw std::invalid_argument("dimension must be 2 or 3");
}

}  // namespace porosph
