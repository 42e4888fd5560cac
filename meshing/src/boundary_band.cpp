#include "boundary_band.hpp"

#include <algorithm>

#include "simplex_geometry.hpp"

namespace porosph::meshing {

BoundaryBand scan_boundary_band(const MeshedModel& m, const Lattice& lat, double radius) {
  BoundaryBand band;
  band.slot.assign(static_cast<size_t>(lat.size()), -1);
  const double r2 = radius * radius;
  const int nv = m.dim;
  for (size_t f = 0; f < m.facet_count(); ++f) {
    if (m.entities[m.facet_entity[f]].role == BoundaryRole::periodic) continue;
    const double* v[3];
    double lo[3], hi[3];
    m.corners(&m.facets[f * nv], nv, v, lo, hi);
    int64_t i0[3] = {0, 0, 0}, i1[3] = {0, 0, 0};
    for (int d = 0; d < m.dim; ++d) lat.range(lo[d] - radius, hi[d] + radius, d, i0[d], i1[d]);
    int64_t u[3];
    double p[3] = {0, 0, 0}, q[3];
    for (u[2] = i0[2]; u[2] <= i1[2]; ++u[2])
      for (u[1] = i0[1]; u[1] <= i1[1]; ++u[1])
        for (u[0] = i0[0]; u[0] <= i1[0]; ++u[0]) {
          // u is unwrapped: its coordinates are those of the image next to this facet.
          for (int d = 0; d < 3; ++d) p[d] = lat.coord(u[d], d);
          if (m.dim == 2)
            geom::closest_on_segment(p, v[0], v[1], q);
          else
            geom::closest_on_triangle(p, v[0], v[1], v[2], q);
          const double d2 = geom::dist2(p, q);
          if (d2 > r2) continue;
          int64_t w[3] = {u[0], u[1], u[2]};
          if (!lat.wrap(w)) continue;
          const int64_t k = lat.index(w);
          int32_t& s = band.slot[k];
          if (s >= 0 && band.points[s].d2 <= d2) continue;  // ties: the first facet keeps it
          if (s < 0) {
            s = static_cast<int32_t>(band.points.size());
            band.points.emplace_back();
          }
          BandPoint& b = band.points[s];
          b.index = k;
          b.d2 = d2;
          b.facet = static_cast<int32_t>(f);
          for (int d = 0; d < 3; ++d) {
            b.x[d] = p[d];
            b.foot[d] = q[d];
          }
        }
  }
  return band;
}

}  // namespace porosph::meshing
