#pragma once
// The particle lattice x = origin + (i + 1/2) dp, the same convention as the solver's box and sphere
// regions, so that meshed particles and case-file regions share one lattice. Periodic axes wrap.
#include <cmath>
#include <cstdint>

namespace porosph::meshing {

struct Lattice {
  int dim = 2;
  double dp = 1;
  double origin[3] = {0, 0, 0};
  int64_t n[3] = {1, 1, 1};  // points along each axis (1 along z in 2D)
  bool periodic[3] = {false, false, false};

  int64_t size() const { return n[0] * n[1] * n[2]; }
  double coord(int64_t i, int d) const { return d < dim ? origin[d] + (static_cast<double>(i) + 0.5) * dp : 0.0; }
  double max(int d) const { return origin[d] + static_cast<double>(n[d]) * dp; }
  int64_t index(const int64_t i[3]) const { return i[0] + n[0] * (i[1] + n[1] * i[2]); }
  void unindex(int64_t k, int64_t i[3]) const {
    i[0] = k % n[0];
    i[1] = (k / n[0]) % n[1];
    i[2] = k / (n[0] * n[1]);
  }
  // Wraps periodic axes into range; false if the point falls outside along a non-periodic axis.
  bool wrap(int64_t i[3]) const {
    for (int d = 0; d < dim; ++d) {
      if (periodic[d]) {
        i[d] %= n[d];
        if (i[d] < 0) i[d] += n[d];
      } else if (i[d] < 0 || i[d] >= n[d]) {
        return false;
      }
    }
    return true;
  }
  // Indices of the points whose coordinate lies in [lo, hi] along d; clipped to the lattice on
  // non-periodic axes only (periodic ones are wrapped by the caller).
  void range(double lo, double hi, int d, int64_t& i0, int64_t& i1) const {
    i0 = static_cast<int64_t>(std::ceil((lo - origin[d]) / dp - 0.5 - 1e-9));
    i1 = static_cast<int64_t>(std::floor((hi - origin[d]) / dp - 0.5 + 1e-9));
    if (!periodic[d]) {
      if (i0 < 0) i0 = 0;
      if (i1 > n[d] - 1) i1 = n[d] - 1;
    }
  }
};

}  // namespace porosph::meshing
