#pragma once
// OmpStepper::make, included only by the units that instantiate it (omp_stepper.hpp).
#include <utility>

#include "backends/cpu/omp_stepper.hpp"
#include "backends/stepper_backend.hpp"

namespace porosph {

template <int D, class Real>
std::unique_ptr<Backend> OmpStepper<D, Real>::make(std::unique_ptr<OmpExec> exec, const PhysicsSetup& setup,
                                                   std::string description, int reach, bool cell_relative,
                                                   SweepOptions sweep) {
  return std::make_unique<StepperBackend<D, Real, OmpExec>>(std::move(exec), setup, std::move(description), reach,
                                                            cell_relative, sweep);
}

}  // namespace porosph
