#include "backends/cpu/omp_stepper_make.hpp"

template struct porosph::OmpStepper<3, double>;
