#include "case/particle_builder.hpp"

#include <algorithm>
#include <cmath>

#include "case/hydrostatic.hpp"
#include "io/io_error.hpp"
#include "io/particle_io.hpp"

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

void add_file_points(const Shape& s, const CaseConfig& c, uint32_t tag, double rho0, std::vector<Point>& out,
                     const std::string& where) {
  VtuData f;
  try {
    f = read_particle_file(s.file);
  } catch (const IoError& e) {
    throw CaseError(where + ": " + e.what());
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
  uint32_t order = 0;
  auto claim = [&](int64_t key, const Point& p) {
    claims.push_back({key, (Tag::is_wall(p.tag) ? 0x80000000u : 0u) | order++, static_cast<uint32_t>(points.size())});
    points.push_back(p);
  };

  for (const auto& r : c.fluids) {
    const uint32_t tag = Tag::make(Kind::fluid, static_cast<uint32_t>(r.phase), 0);
    const double rho0 = s.phases[r.phase].rho0;
    if (r.shape.type == Shape::Type::file) {
      add_file_points(r.shape, c, tag, rho0, loose, r.where);
      continue;
    }
    for_lattice_points(L, r.shape, s.dim, [&](int64_t key, const double x[3]) {
      claim(key, Point{{x[0], x[1], x[2]}, {r.velocity[0], r.velocity[1], r.velocity[2]}, tag, rho0});
    });
  }
  for (const auto& w : c.walls) {
    const uint32_t tag = Tag::make(Kind::wall, static_cast<uint32_t>(w.phase), static_cast<uint32_t>(w.group));
    const double rho0 = s.phases[w.phase].rho0;
    if (w.shape.type == Shape::Type::file) {
      add_file_points(w.shape, c, tag, rho0, loose, w.where);
      continue;
    }
    const double skin = c.wall_layers * s.dp;
    for_lattice_points(L, w.shape, s.dim, [&](int64_t key, const double x[3]) {
      if (w.hollow && depth_inside(w.shape, s.dim, x) > skin) return;
      claim(key, Point{{x[0], x[1], x[2]}, {0, 0, 0}, tag, rho0});
    });
  }
  std::sort(claims.begin(), claims.end(), [](const Claim& a, const Claim& b) {
    return a.key != b.key ? a.key < b.key : a.rank < b.rank;
  });

  ParticleSet ps;
  ps.dim = s.dim;
  const double vol = std::pow(s.dp, s.dim);
  auto add = [&](const Point& p) {
    const double v0[3] = {Tag::is_fluid(p.tag) ? p.v[0] : 0.0, Tag::is_fluid(p.tag) ? p.v[1] : 0.0,
                          Tag::is_fluid(p.tag) ? p.v[2] : 0.0};
    ps.add(p.x, v0, p.rho0, p.rho0 * vol, p.tag);
  };
  for (size_t k = 0; k < claims.size(); ++k)
    if (k + 1 == claims.size() || claims[k + 1].key != claims[k].key) add(points[claims[k].point]);
  for (const auto& p : loose) add(p);

  if (ps.count(Kind::fluid) == 0)
    throw CaseError(c.file.string() + ": the [[fluid]] regions contain no particle (regions outside the domain, or "
                                      "smaller than dp?)");
  if (s.mp.hydrostatic_start) apply_hydrostatic_start(ps, s);
  return ps;
}

}  // namespace porosph
