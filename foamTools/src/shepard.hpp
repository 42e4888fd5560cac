#pragma once
// Shepard-normalised kernel interpolation of particle values to arbitrary points (cell centres):
//   f(x) = sum_j f_j W(x - x_j, h) / sum_j W(x - x_j, h)
// with the solver's Wendland C2 kernel (support 2h). Normalising by sum_j W, not by sum_j V_j W, keeps
// constants exact and the result a convex combination of the particle values within 2h, so it never
// overshoots; linear fields are reproduced up to the offset of the kernel-weighted particle centroid
// from x (zero on a full, symmetric neighbourhood), quadratic ones with a bias of the kernel's second
// moment (see foamTools/README.md for the numbers).
// The support of a point, S(x) = sum_j V_j W(x - x_j, h) with V_j = m_j / rho_j, is about 1 inside the
// fluid, 1/2 on a flat wall and 0 far from any particle; points with S below a threshold get the value
// of their nearest particle (or zero) instead: the documented fallback.
#include <cstddef>
#include <vector>

#include "foam_reader.hpp"

namespace porosph::foam {

struct ShepardSettings {
  int dim = 2;   // 2: distances in x, y only (a 2D SPH run on an extruded mesh)
  double h = 0;  // smoothing length
  double min_support = 0.1;
  enum class Fallback { nearest, zero } fallback = Fallback::nearest;
  bool periodic[3] = {false, false, false};  // minimum-image distances across the box below
  double box_min[3] = {0, 0, 0}, box_max[3] = {0, 0, 0};
};

class ShepardInterpolator {
 public:
  // particles: positions and volumes of the particles that take part (walls excluded by the caller).
  ShepardInterpolator(const std::vector<Vec3>& particles, const std::vector<double>& volumes,
                      const std::vector<Vec3>& targets, const ShepardSettings& settings);

  // values: one row of `components` values per particle; returns one row per target.
  std::vector<double> apply(const std::vector<double>& values, int components) const;

  const std::vector<double>& support() const { return support_; }
  size_t fallback_count() const { return fallback_count_; }
  size_t targets() const { return offsets_.size() - 1; }

 private:
  // Per target: normalised weights of its particles (a sparse row), so that every field costs one pass.
  std::vector<size_t> offsets_, index_;
  std::vector<double> weight_;
  std::vector<double> support_;
  size_t fallback_count_ = 0;
};

}  // namespace porosph::foam
