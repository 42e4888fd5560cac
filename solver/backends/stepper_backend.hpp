#pragma once
// Adapts a Stepper (one dimension, precision and Exec) to the Backend interface.
#include "backends/backend.hpp"
#include "sph/make_params.hpp"
#include "sph/make_species_params.hpp"
#include "sph/stepper.hpp"

namespace porosph {

template <int D, class Real, class Exec>
class StepperBackend final : public Backend {
 public:
  StepperBackend(std::unique_ptr<Exec> exec, const PhysicsSetup& setup, std::string description, int reach,
                 bool cell_relative, SweepOptions sweep = {})
      : exec_(std::move(exec)),
        stepper_(*exec_, make_grid<D, Real>(setup, reach, cell_relative, sweep), make_sph_params<D, Real>(setup),
                 setup.integrator, setup.verlet_reset, make_species_params<Real>(setup), sweep.fixed_terms),
        description_(std::move(description)) {}

  std::string description() const override { return description_; }
  void upload(const ParticleSet& ps) override { stepper_.upload(ps); }
  StepStats step(double dt) override { return stepper_.step(dt); }
  StepStats stats() override { return stepper_.stats(); }
  Totals totals() override { return stepper_.totals(); }
  SpeciesTotals species_totals() override { return stepper_.species_totals(); }
  void download(ParticleSet& ps) override { stepper_.download(ps); }
  void enable_timing(bool on) override { stepper_.enable_timing(on); }
  StageTimes stage_times() const override { return stepper_.stage_times(); }
  size_t memory_bytes() const override { return exec_->allocated_bytes(); }
  StepperState save_state() override { return stepper_.save_state(); }
  void restore_state(const StepperState& s) override { stepper_.restore_state(s); }
  TermSet term_set() const override { return stepper_.term_set(); }
  uint64_t sorts() const override { return stepper_.sorts(); }

 private:
  std::unique_ptr<Exec> exec_;
  Stepper<D, Real, Exec> stepper_;
  std::string description_;
};

}  // namespace porosph
