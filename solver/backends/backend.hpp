#pragma once
// What the run driver sees of a backend: upload particles, advance, reduce, download. Backends are
// Stepper<D, Real, Exec> behind this interface; they own the memory and the parallel loops only.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "neighbours/sweep_options.hpp"
#include "sph/particle_set.hpp"
#include "sph/physics_setup.hpp"
#include "sph/step_stats.hpp"
#include "sph/stepper_state.hpp"

namespace porosph {

enum class TermSet : int;  // sph/term_set.hpp

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string description() const = 0;  // e.g. "cpu (OpenMP, 2 threads, double)"
  virtual void upload(const ParticleSet& ps) = 0;
  virtual StepStats step(double dt) = 0;
  virtual StepStats stats() = 0;
  virtual Totals totals() = 0;
  virtual SpeciesTotals species_totals() = 0;  // amount of each species in the fluid
  virtual void download(ParticleSet& ps) = 0;
  virtual void enable_timing(bool on) = 0;  // per-stage timing (synchronises; benchmarks only)
  virtual StageTimes stage_times() const = 0;
  virtual size_t memory_bytes() const = 0;  // particle and neighbour-search storage held by the backend
  virtual StepperState save_state() = 0;    // everything a checkpoint needs, in the backend's order
  virtual void restore_state(const StepperState& s) = 0;
  virtual TermSet term_set() const = 0;  // the terms the fluid sweeps are built for, for the uploaded particles
  virtual uint64_t sorts() const = 0;    // cell sorts since the upload or restore (fewer than steps with a skin)
};

// Raised when a requested backend cannot run here (no GPU, built without CUDA).
class BackendUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BackendOptions {
  std::string device = "cpu";  // cpu | cuda | cpu-float (the GPU's storage and precision on the CPU, for tests)
  int threads = 0;             // CPU threads, 0: OpenMP default
  int gpu = 0;                 // CUDA device index
  int reach = 0;               // neighbour cells per support (1, 2 or 3); 0: the backend's default
  bool cell_by_cell = false;   // cell-relative storage (cuda, cpu-float): sweep adjacent cells one by one,
                               // not by rows (the same sums; for benchmarks)
  bool no_cull = false;        // sweep every adjacent cell, also those beyond a particle's reach (the same
                               // sums; for benchmarks)
  bool generic_terms = false;  // the fluid sweep that reads every term switch from the case, also where
                               // one is built for its terms (the same sums; for benchmarks and tests)
  // cell-relative storage: cells' particles ordered by x, each row walk stopped past the particle's reach
  // (the same pairs); unset: the backend's default (on for CUDA in 3D)
  std::optional<bool> x_order = std::nullopt;
  bool row_masks = false;  // cell-relative storage: test a row's candidates into a bit mask before summing
                           // their pairs (the same sums; for benchmarks and tests)
};

std::unique_ptr<Backend> make_backend(const PhysicsSetup& setup, const BackendOptions& opt);
std::unique_ptr<Backend> make_cpu_backend(const PhysicsSetup& setup, int threads, int reach = 0,
                                          SweepOptions sweep = {});
std::unique_ptr<Backend> make_cpu_float_backend(const PhysicsSetup& setup, int threads, int reach = 0,
                                                SweepOptions sweep = {});
std::unique_ptr<Backend> make_cuda_backend(const PhysicsSetup& setup, int gpu, int reach = 0, SweepOptions sweep = {});
bool cuda_backend_compiled();
bool cuda_device_available(std::string* why = nullptr);

}  // namespace porosph
