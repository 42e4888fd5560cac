#pragma once
// Uniform numbers reproducible across compilers and platforms: std::mt19937_64 is specified exactly,
// the standard distributions are not, so the conversion to [0, 1) is done here.
#include <cstdint>
#include <random>

namespace porosph::meshing::gen {

class Uniform {
 public:
  explicit Uniform(uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace porosph::meshing::gen
