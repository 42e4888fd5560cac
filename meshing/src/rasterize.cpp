#include "rasterize.hpp"

#include <algorithm>

#include "simplex_geometry.hpp"

namespace porosph::meshing {

std::vector<uint8_t> rasterize_fluid(const MeshedModel& m, const Lattice& lat) {
  std::vector<uint8_t> inside(static_cast<size_t>(lat.size()), 0);
  const int nv = m.dim + 1;
  const size_t count = m.simplices.size() / static_cast<size_t>(nv);
  for (size_t s = 0; s < count; ++s) {
    const double* v[4];
    double lo[3], hi[3];
    m.corners(&m.simplices[s * nv], nv, v, lo, hi);
    int64_t i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
    for (int d = 0; d < m.dim; ++d) {
      lat.range(lo[d], hi[d], d, i0[d], i1[d]);
      // The model lies inside the lattice box, so clipping periodic axes loses nothing.
      i0[d] = std::max<int64_t>(i0[d], 0);
      i1[d] = std::min<int64_t>(i1[d], lat.n[d] - 1);
    }
    int64_t i[3];
    double p[3] = {0, 0, 0};
    for (i[2] = i0[2]; i[2] <= i1[2]; ++i[2])
      for (i[1] = i0[1]; i[1] <= i1[1]; ++i[1])
        for (i[0] = i0[0]; i[0] <= i1[0]; ++i[0]) {
          const int64_t k = lat.index(i);
          if (inside[k]) continue;
          for (int d = 0; d < 3; ++d) p[d] = lat.coord(i[d], d);
          const bool in =
              m.dim == 2 ? geom::in_triangle(p, v[0], v[1], v[2]) : geom::in_tetrahedron(p, v[0], v[1], v[2], v[3]);
          if (in) inside[k] = 1;
        }
  }
  return inside;
}

}  // namespace porosph::meshing
