#pragma once
// The CPU backend's stepper for one dimension and precision. Each of the four is instantiated in a
// translation unit of its own (omp_stepper_<D>d_<real>.cpp, through omp_stepper_make.hpp), so that a
// build on several cores compiles them side by side: in one unit they were the longest step of every
// build on 2 cores (82 s in Release, 706 s under ASan + UBSan, where the rest took 200 s).
#include <memory>
#include <string>

#include "backends/backend.hpp"
#include "backends/cpu/omp_exec.hpp"

namespace porosph {

template <int D, class Real>
struct OmpStepper {
  static std::unique_ptr<Backend> make(std::unique_ptr<OmpExec> exec, const PhysicsSetup& setup,
                                       std::string description, int reach, bool cell_relative, SweepOptions sweep);
};

extern template struct OmpStepper<2, double>;
extern template struct OmpStepper<3, double>;
extern template struct OmpStepper<2, float>;
extern template struct OmpStepper<3, float>;

}  // namespace porosph
