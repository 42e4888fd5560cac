#include "case/particle_builder.hpp"

#include <algorithm>
#include <cmath>

#include "case/hydrostatic.hpp"
#include "io/io_error.hpp"
#include "io/particle_io.hpp"
#include "sph/make_species_params.hpp"

namespace porosph {

namespace {

struct Lattice {
  int dim;
  double origin[3], dp;
  int64_t count[3];  // lattice points along each axis inside the domain

  explicit Lattice(const PhysicsSetup& s) : dim(s.dim), dp(s.dp) {
    for (int d = 0; d < 3; ++d) {
      origin[d] = s.domain_min[d];
      count[d] = d < dim ? static_cast<int64_t>(std::floor((s.domain_max[d] - s.domain_min[d]) / dp + 1e-9)) : 1;
    }
  }
  double coord(int64_t i, int d) const { return origin[d] + (static_cast<double>(i) + 0.5) * dp; }
  // Index range of lattice points whose coordinate lies in [lo, hi], clipped to the domain.
  void range(double lo, double hi, int d, int64_t& i0, int64_t& i1) const {
    i0 = static_cast<int64_t>(std::ceil((lo - origin[d]) / dp - 0.5 - 1e-9));
    i1 = static_cast<int64_t>(std::floor((hi - origin[d]) / dp - 0.5 + 1e-9));
    i0 = std::max<int64_t>(i0, 0);
    i1 = std::min<int64_t>(i1, count[d] - 1);
  }
  int64_t key(const int64_t i[3]) const { return i[0] + count[0] * (i[1] + count[1] * i[2]); }
};

struct Point {
  double x[3];
  double v[3];
  uint32_t tag;
  double rho0;
  int32_t region;    // fluids first, then walls: where the concentrations come from
  int32_t row = -1;  // file particles: their row in the file
};

template <class Visit>
void for_lattice_points(const Lattice& L, const Shape& s, int dim, Visit&& visit) {
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    if (s.type == Shape::Type::sphere) {
      lo[d] = s.centre[d] - s.radius;
      hi[d] = s.centre[d] + s.radius;
    } else {
      lo[d] = s.min[d];
      hi[d] = s.max[d];
    }
  }
  int64_t r0[3] = {0, 0, 0}, r1[3] = {0, 0, 0};
  for (int d = 0; d < dim; ++d) L.range(lo[d], hi[d], d, r0[d], r1[d]);
  int64_t i[3];
  for (i[2] = r0[2]; i[2] <= r1[2]; ++i[2])
    for (i[1] = r0[1]; i[1] <= r1[1]; ++i[1])
      for (i[0] = r0[0]; i[0] <= r1[0]; ++i[0]) {
        double x[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = L.coord(i[d], d);
        if (s.type == Shape::Type::sphere) {
          double r2 = 0;
          for (int d = 0; d < dim; ++d) r2 += (x[d] - s.centre[d]) * (x[d] - s.centre[d]);
          if (r2 > s.radius * s.radius * (1 + 1e-12)) continue;
        }
        visit(L.key(i), x);
      }
}

// Distance from x to the surface of a box or sphere it lies in (for hollow walls).
double depth_inside(const Shape& s, int dim, const double x[3]) {
  if (s.type == Shape::Type::sphere) {
    double r2 = 0;
    for (int d = 0; d < dim; ++d) r2 += (x[d] - s.centre[d]) * (x[d] - s.centre[d]);
    return s.radius - std::sqrt(r2);
  }
  double depth = 1e300;
  for (int d = 0; d < dim; ++d) depth = std::min({depth, x[d] - s.min[d], s.max[d] - x[d]});
  return depth;
}

// Per species, the file's C.<name> array (empty when the file has none: the region's value is used).
using FileConcentrations = std::vector<std::vector<double>>;

void add_file_points(const Shape& s, const CaseConfig& c, uint32_t tag, double rho0, int32_t region,
                     std::vector<Point>& out, FileConcentrations& conc, const std::string& where) {
  VtuData f;
  try {
    f = read_particle_file(s.file);
  } catch (const IoError& e) {
    throw CaseError(where + ": " + e.what());
  }
  for (const auto& sp : c.physics.transport.species) {
    const VtuArray* a = f.find("C." + sp.name);
    conc.push_back(a && a->components == 1 ? a->as_double() : std::vector<double>());
  }
  const VtuArray* va = f.find("velocity");
  const std::vector<double> vel = va ? va->as_double() : std::vector<double>();
  const int vc = va ? va->components : 0;
  for (size_t i = 0; i < f.size(); ++i) {
    Point p{};
    for (int d = 0; d < 3; ++d) {
      p.x[d] = d < c.physics.dim ? f.points[3 * i + d] : 0.0;
      p.v[d] = va && d < vc && d < c.physics.dim ? vel[vc * i + d] : 0.0;
    }
    for (int d = 0; d < c.physics.dim; ++d)
      if (!std::isfinite(p.x[d]))
        throw CaseError(where + ": particle file '" + s.file.string() + "' has a non-finite position at point " +
                        std::to_string(i));
    p.tag = tag;
    p.rho0 = rho0;
    p.region = region;
    p.row = static_cast<int32_t>(i);
    out.push_back(p);
  }
}

}  // namespace

ParticleSet build_particles(const CaseConfig& c) {
  const PhysicsSetup& s = c.physics;
  const Lattice L(s);
  // Every lattice point a region claims, in claim order; sorting by (key, wall, order) and keeping the
  // last claim of each key applies the rules (later regions win, walls win over fluid) without a hash
  // map, which matters at tens of millions of points.
  struct Claim {
    int64_t key;
    uint32_t rank;  // wall flag in the top bit, then claim order
    uint32_t point;
  };
  std::vector<Claim> claims;
  std::vector<Point> points;
  std::vector<Point> loose;  // file particles
  std::vector<FileConcentrations> file_conc(c.fluids.size() + c.walls.size());
  uint32_t order = 0;
  auto claim = [&](int64_t key, const Point& p) {
    claims.push_back({key, (Tag::is_wall(p.tag) ? 0x80000000u : 0u) | order++, static_cast<uint32_t>(points.size())});
    points.push_back(p);
  };

  for (size_t ri = 0; ri < c.fluids.size(); ++ri) {
    const FluidRegion& r = c.fluids[ri];
    const uint32_t tag = Tag::make(Kind::fluid, static_cast<uint32_t>(r.phase), 0);
    const double rho0 = s.phases[r.phase].rho0;
    const auto region = static_cast<int32_t>(ri);
    if (r.shape.type == Shape::Type::file) {
      add_file_points(r.shape, c, tag, rho0, region, loose, file_conc[ri], r.where);
      continue;
    }
    for_lattice_points(L, r.shape, s.dim, [&](int64_t key, const double x[3]) {
      claim(key, Point{{x[0], x[1], x[2]}, {r.velocity[0], r.velocity[1], r.velocity[2]}, tag, rho0, region});
    });
  }
  for (size_t wi = 0; wi < c.walls.size(); ++wi) {
    const WallRegion& w = c.walls[wi];
    const uint32_t tag = Tag::make(Kind::wall, static_cast<uint32_t>(w.phase), static_cast<uint32_t>(w.group));
    const double rho0 = s.phases[w.phase].rho0;
    const auto region = static_cast<int32_t>(c.fluids.size() + wi);
    if (w.shape.type == Shape::Type::file) {
      add_file_points(w.shape, c, tag, rho0, region, loose, file_conc[region], w.where);
      continue;
    }
    const double skin = c.wall_layers * s.dp;
    for_lattice_points(L, w.shape, s.dim, [&](int64_t key, const double x[3]) {
      if (w.hollow && depth_inside(w.shape, s.dim, x) > skin) return;
      claim(key, Point{{x[0], x[1], x[2]}, {0, 0, 0}, tag, rho0, region});
    });
  }
  std::sort(claims.begin(), claims.end(),
            [](const Claim& a, const Claim& b) { return a.key != b.key ? a.key < b.key : a.rank < b.rank; });

  ParticleSet ps;
  ps.dim = s.dim;
  const double vol = std::pow(s.dp, s.dim);
  const size_t ns = s.transport.species.size();
  ps.conc.resize(ns);
  const MiscibleLaw<double> law = make_species_params<double>(s).miscible;
  auto add = [&](const Point& p) {
    const double v0[3] = {Tag::is_fluid(p.tag) ? p.v[0] : 0.0, Tag::is_fluid(p.tag) ? p.v[1] : 0.0,
                          Tag::is_fluid(p.tag) ? p.v[2] : 0.0};
    double ci[kMaxSpecies] = {};
    const auto& values = p.region < static_cast<int32_t>(c.fluids.size())
                             ? c.fluids[p.region].concentration
                             : c.walls[p.region - c.fluids.size()].concentration;
    for (size_t k = 0; k < ns; ++k) {
      const auto& from_file = file_conc[p.region];
      ci[k] = p.row >= 0 && !from_file[k].empty() ? from_file[k][p.row] : k < values.size() ? values[k] : 0.0;
      ps.conc[k].push_back(ci[k]);
    }
    // Miscible fluid starts at the reference density its concentrations give, with its mass.
    const double rho0 = Tag::is_fluid(p.tag) ? mixed_reference_density(law, p.rho0, ci) : p.rho0;
    if (!(rho0 > 0))
      throw CaseError(c.file.string() + ": particle at (" + std::to_string(p.x[0]) + ", " + std::to_string(p.x[1]) +
                      ") gets a reference density " + std::to_string(rho0) + " from its miscible concentrations");
    ps.add(p.x, v0, rho0, rho0 * vol, p.tag);
  };
  for (size_t k = 0; k < claims.size(); ++k)
    if (k + 1 == claims.size() || claims[k + 1].key != claims[k].key) add(points[claims[k].point]);
  for (const auto& p : loose) add(p);

  if (ps.count(Kind::fluid) == 0)
    throw CaseError(c.file.string() +
                    ": the [[fluid]] regions contain no particle (regions outside the domain, or "
                    "smaller than dp?)");
  if (s.mp.hydrostatic_start) apply_hydrostatic_start(ps, s);
  return ps;
}

}  // namespace porosph
