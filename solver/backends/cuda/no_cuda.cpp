// Linked instead of the CUDA backend when nvcc was not found or POROSPH_ENABLE_CUDA is off.
#include "backends/backend.hpp"

namespace porosph {

bool cuda_backend_compiled() { return false; }
bool cuda_device_available(std::string* why) {
  if (why) *why = "this porosph was built without the CUDA backend (nvcc not found or POROSPH_ENABLE_CUDA=OFF)";
  return false;
}
std::unique_ptr<Backend> make_cuda_backend(const PhysicsSetup&, int, int, SweepOptions) {
  throw BackendUnavailable("this porosph was built without the CUDA backend");
}

}  // namespace porosph
