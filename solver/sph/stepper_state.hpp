#pragma once
// A backend's complete state as plain bytes, array by array, in the backend's own particle order: what a
// checkpoint stores so that a restarted run continues bit for bit (same order, same sums).
#include <cstdint>
#include <string>
#include <vector>

namespace porosph {

struct StateArray {
  std::string name;
  uint32_t element_size = 0;  // bytes per element
  std::vector<unsigned char> bytes;
};

struct StepperState {
  uint32_t dim = 0;
  uint32_t real_size = 0;  // sizeof(Real) of the backend that wrote it
  uint32_t n = 0;
  uint64_t counter = 0;  // integrator step counter (Verlet reset phase)
  std::vector<StateArray> arrays;
};

}  // namespace porosph
