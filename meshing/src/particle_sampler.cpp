#include "particle_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "boundary_band.hpp"
#include "mesh_error.hpp"
#include "rasterize.hpp"
#include "simplex_geometry.hpp"

namespace porosph::meshing {

size_t ParticleSample::wall_count() const {
  size_t n = 0;
  for (const auto& w : walls) n += w.size();
  return n;
}

Lattice make_lattice(const MeshedModel& m, double dp, int layers, const std::string& file) {
  Lattice lat;
  lat.dim = m.dim;
  lat.dp = dp;
  for (const auto& e : m.entities)
    if (e.role == BoundaryRole::periodic && e.periodic_axis >= 0) lat.periodic[e.periodic_axis] = true;
  for (int d = 0; d < m.dim; ++d) {
    const double len = m.box_max[d] - m.box_min[d];
    const double cells = len / dp;
    if (lat.periodic[d]) {
      // The lattice must close on itself across the periodic boundary, as the solver requires.
      const double whole = std::round(cells);
      if (whole < 1 || std::abs(cells - whole) > 1e-6 * whole) {
        std::ostringstream s;
        s.precision(10);
        s << file << ": the periodic length along "
          << "xyz"[d] << " (" << len << ") is " << cells << " dp, not a whole number: choose dp = " << len
          << "/n (e.g. " << len / std::max(1.0, whole) << ")";
        throw MeshError(s.str());
      }
      lat.origin[d] = m.box_min[d];
      lat.n[d] = static_cast<int64_t>(whole);
    } else {
      lat.origin[d] = m.box_min[d] - layers * dp;
      lat.n[d] = static_cast<int64_t>(std::ceil(cells - 1e-9)) + 2 * layers;
    }
  }
  if (static_cast<double>(lat.n[0]) * static_cast<double>(lat.n[1]) * static_cast<double>(lat.n[2]) > 2e9)
    throw MeshError(file + ": dp is too small for this model: the particle lattice would exceed 2e9 points");
  return lat;
}

namespace {

class Sampler {
 public:
  Sampler(const MeshedModel& m, SurfaceProjector* cad, const SampleOptions& o, const std::string& file)
      : m_(m), cad_(cad), opt_(o), file_(file) {}

  ParticleSample run() {
    out_.h = opt_.h_over_dp * opt_.dp;
    out_.layers = opt_.layers > 0 ? opt_.layers : static_cast<int>(std::ceil(2 * out_.h / opt_.dp - 1e-9));
    reach_ = out_.layers * opt_.dp;
    out_.lattice = make_lattice(m_, opt_.dp, out_.layers, file_);
    const Lattice& lat = out_.lattice;
    inside_ = rasterize_fluid(m_, lat);
    out_.cad_band = cad_band();
    band_ = scan_boundary_band(m_, lat, std::max(reach_, out_.cad_band) * (1 + 1e-9));
    correct_near_boundary();
    make_stencil();
    collect_walls();
    collect_fluid();
    out_.inside = std::move(inside_);
    return std::move(out_);
  }

 private:
  const MeshedModel& m_;
  SurfaceProjector* cad_;
  const SampleOptions& opt_;
  const std::string& file_;
  ParticleSample out_;
  double reach_ = 0;  // layers * dp
  std::vector<uint8_t> inside_;
  BoundaryBand band_;
  std::vector<std::array<int64_t, 3>> stencil_;

  const double* facet_normal(int32_t f) const { return &m_.facet_normal[3 * static_cast<size_t>(f)]; }
  int facet_entity(int32_t f) const { return m_.facet_entity[f]; }

  // The exact closest point and normal (turned into the fluid) behind facet f for x, if the CAD can
  // tell and agrees with the mesh foot within `tol`.
  bool exact(const BandPoint& b, double tol, double c[3], double n[3]) const {
    if (!cad_ || !cad_->project(facet_entity(b.facet), b.x, c, n)) return false;
    if (geom::dist2(c, b.foot) > tol * tol) return false;  // found another part of the surface
    if (geom::dot(n, facet_normal(b.facet)) < 0)
      for (int d = 0; d < 3; ++d) n[d] = -n[d];
    return true;
  }

  // How far the boundary mesh strays from the CAD surface: the largest distance of a facet's centre
  // from the surface, times a safety factor (the centre of a chord is where an arc is farthest).
  double cad_band() const {
    if (!cad_) return 0;
    const int nv = m_.dim;
    double worst = 0;
    for (size_t f = 0; f < m_.facet_count(); ++f) {
      if (m_.entities[m_.facet_entity[f]].role == BoundaryRole::periodic) continue;
      double g[3] = {0, 0, 0}, c[3], n[3];
      for (int k = 0; k < nv; ++k)
        for (int d = 0; d < 3; ++d) g[d] += m_.node(m_.facets[f * nv + k])[d] / nv;
      if (!cad_->project(m_.facet_entity[f], g, c, n)) continue;
      const double dev = std::sqrt(geom::dist2(g, c));
      if (dev < m_.mesh_size) worst = std::max(worst, dev);  // beyond that it found another surface
    }
    return worst > 0 ? 3 * worst + 1e-6 * opt_.dp : 0;
  }

  // Lattice points within cad_band of the boundary mesh: the side of the true surface decides.
  void correct_near_boundary() {
    const double band2 = out_.cad_band * out_.cad_band;
    for (const BandPoint& b : band_.points) {
      if (b.d2 > band2) continue;
      double c[3], n[3];
      if (!exact(b, 2 * out_.cad_band, c, n)) continue;
      double v[3];
      geom::sub(b.x, c, v);
      const double len = geom::norm(v);
      if (len == 0) continue;
      const double s = geom::dot(v, n) / len;
      if (std::abs(s) < 0.5) continue;  // near an edge or corner of the surface: keep the mesh's verdict
      const uint8_t fluid = s > 0 ? 1 : 0;
      if (inside_[b.index] != fluid) {
        inside_[b.index] = fluid;
        ++out_.cad_reclassified;
      }
    }
  }

  void make_stencil() {
    const Lattice& lat = out_.lattice;
    const int64_t r = out_.layers;
    const double r2 = (reach_ / lat.dp) * (reach_ / lat.dp) * (1 + 1e-9);
    const int64_t rz = lat.dim == 3 ? r : 0;
    for (int64_t k = -rz; k <= rz; ++k)
      for (int64_t j = -r; j <= r; ++j)
        for (int64_t i = -r; i <= r; ++i)
          if ((i || j || k) && static_cast<double>(i * i + j * j + k * k) <= r2) stencil_.push_back({i, j, k});
    // Nearest offsets first: a fluid neighbour is usually found at once.
    std::sort(stencil_.begin(), stencil_.end(), [](const auto& a, const auto& b) {
      return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] < b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
    });
  }

  bool fluid_within_reach(int64_t k) const {
    const Lattice& lat = out_.lattice;
    int64_t i[3];
    lat.unindex(k, i);
    for (const auto& o : stencil_) {
      int64_t j[3] = {i[0] + o[0], i[1] + o[1], i[2] + o[2]};
      if (lat.wrap(j) && inside_[lat.index(j)]) return true;
    }
    return false;
  }

  void collect_walls() {
    const Lattice& lat = out_.lattice;
    std::map<std::string, WallGroup> groups;
    for (const auto& e : m_.entities)
      if (e.role == BoundaryRole::wall) groups[e.group].name = e.group;
    const double reach2 = reach_ * reach_ * (1 + 1e-9);
    const double tol = m_.mesh_size + 2 * out_.cad_band;
    // In lattice order, so that the files are reproducible.
    std::vector<const BandPoint*> order;
    for (const BandPoint& b : band_.points)
      if (b.d2 <= reach2 && !inside_[b.index] && m_.entities[facet_entity(b.facet)].role == BoundaryRole::wall)
        order.push_back(&b);
    std::sort(order.begin(), order.end(), [](const BandPoint* a, const BandPoint* b) { return a->index < b->index; });
    for (const BandPoint* b : order) {
      if (!fluid_within_reach(b->index)) continue;
      double dist = 0, n[3];
      double c[3], nc[3];
      bool measured = false;
      if (exact(*b, tol, c, nc)) {
        double to[3];
        geom::sub(c, b->x, to);
        dist = geom::norm(to);
        if (dist < 1e-9 * opt_.dp) {
          for (int d = 0; d < 3; ++d) n[d] = nc[d];
          measured = true;
        } else if (geom::dot(to, facet_normal(b->facet)) > 0) {
          for (int d = 0; d < 3; ++d) n[d] = to[d] / dist;
          measured = true;
        }
      }
      if (!measured) {
        // On the mesh: towards the closest point of the closest facet.
        double to[3];
        geom::sub(b->foot, b->x, to);
        dist = std::sqrt(b->d2);
        const double* fn = facet_normal(b->facet);
        for (int d = 0; d < 3; ++d) n[d] = dist > 1e-9 * opt_.dp ? to[d] / dist : fn[d];
        ++out_.mesh_normals;
      }
      WallGroup& g = groups[m_.entities[facet_entity(b->facet)].group];
      int64_t i[3];
      lat.unindex(b->index, i);
      for (int d = 0; d < 3; ++d) {
        g.position.push_back(lat.coord(i[d], d));
        g.normal.push_back(n[d]);
      }
      g.distance.push_back(dist);
    }
    for (auto& [name, g] : groups) {
      if (g.size() == 0)
        out_.empty_groups.push_back(name);
      else
        out_.walls.push_back(std::move(g));
    }
  }

  void collect_fluid() {
    const Lattice& lat = out_.lattice;
    int64_t i[3];
    for (int64_t k = 0; k < lat.size(); ++k) {
      if (!inside_[k]) continue;
      lat.unindex(k, i);
      for (int d = 0; d < 3; ++d) out_.fluid.push_back(lat.coord(i[d], d));
    }
    double box = 1;
    for (int d = 0; d < m_.dim; ++d) box *= m_.box_max[d] - m_.box_min[d];
    out_.porosity_sampled = static_cast<double>(out_.fluid_count()) * std::pow(opt_.dp, m_.dim) / box;
    out_.porosity_geometry = m_.fluid_measure / box;
    if (out_.fluid_count() == 0)
      throw MeshError(file_ + ": no lattice point falls inside the \"fluid\" region: dp is too large for it");
  }
};

}  // namespace

ParticleSample sample_particles(const MeshedModel& m, SurfaceProjector* cad, const SampleOptions& o,
                                const std::string& file) {
  if (!(o.dp > 0)) throw MeshError("dp must be > 0");
  return Sampler(m, cad, o, file).run();
}

}  // namespace porosph::meshing
