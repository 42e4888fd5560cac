#include "backends/backend.hpp"

namespace porosph {

std::unique_ptr<Backend> make_backend(const PhysicsSetup& setup, const BackendOptions& opt) {
  if (opt.reach < 0 || opt.reach > 3) throw std::invalid_argument("neighbour cells per support must be 1, 2 or 3");
  const SweepOptions sweep{!opt.cell_by_cell, !opt.no_cull, !opt.generic_terms, opt.x_order, opt.row_masks};
  if (opt.device == "cpu") {
    // positions in double are absolute, not relative to their cell, which both loops need
    if (opt.x_order.value_or(false) || opt.row_masks)
      throw std::invalid_argument(
          "--x-order and --row-masks apply to cell-relative storage: --device cuda or cpu-float");
    return make_cpu_backend(setup, opt.threads, opt.reach, sweep);
  }
  if (opt.device == "cpu-float") return make_cpu_float_backend(setup, opt.threads, opt.reach, sweep);
  if (opt.device == "cuda") {
    std::string why;
    if (!cuda_device_available(&why)) throw BackendUnavailable("--device cuda: " + why);
    return make_cuda_backend(setup, opt.gpu, opt.reach, sweep);
  }
  throw std::invalid_argument("unknown device '" + opt.device + "' (expected cpu or cuda)");
}

}  // namespace porosph
