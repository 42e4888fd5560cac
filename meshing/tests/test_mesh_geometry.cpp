// .geo -> particles against exact geometry: porosity of disc and sphere arrays, full kernel support for
// every fluid particle, no wall deeper than the support, no fluid inside a grain, radial wall normals.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/geo_writer.hpp"
#include "generators/grain_arrays.hpp"
#include "mesh_test_support.hpp"

using namespace porosph::meshing;
using namespace porosph::meshing::test;
using porosph::test::TempDir;

namespace {

gen::Pack array_cell(const std::string& lattice, double c, double dp = 0) {
  gen::ArrayOptions o;
  o.lattice = gen::parse_array_lattice(lattice);
  o.solid_fraction = c;
  o.cell = 1e-3;
  o.dp = dp;
  return gen::regular_array(o);
}

// Lattice points x = (i + 1/2) dp of the box outside every grain (periodic images included): what an
// exact classification finds.
size_t exact_fluid_points(const gen::Pack& p, double dp) {
  const std::vector<gen::Grain> grains = with_images(p);
  const int nx = static_cast<int>(std::lround(p.max[0] / dp)), ny = static_cast<int>(std::lround(p.max[1] / dp));
  size_t n = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      bool solid = false;
      for (const auto& g : grains) solid = solid || std::hypot((i + 0.5) * dp - g.c[0], (j + 0.5) * dp - g.c[1]) < g.r;
      n += !solid;
    }
  return n;
}

gen::Pack random_rock(bool periodic) {
  gen::RandomPackOptions o;
  o.size[0] = 1.2e-3;
  o.size[1] = 0.8e-3;
  o.periodic[0] = o.periodic[1] = periodic;
  o.porosity = 0.6;
  o.r_min = 6e-5;
  o.r_max = 1.4e-4;
  o.min_gap = 4e-5;  // 2 dp at dp = 2e-5
  o.seed = 11;
  return gen::random_pack(o);
}

std::string geo_of(const gen::Pack& p) { return gen::geo_text(p, gen::GeoOptions{}); }

double relative_error(double a, double b) { return std::abs(a / b - 1); }

// Every lattice point within the kernel support 2h of a fluid particle holds a particle (fluid or wall);
// periodic axes wrap, points outside the domain along other axes count as missing.
size_t missing_support(const ParticleSample& s, const std::vector<uint8_t>& occ) {
  const Lattice& lat = s.lattice;
  const int64_t r = static_cast<int64_t>(std::ceil(2 * s.h / lat.dp));
  const double r2 = (2 * s.h / lat.dp) * (2 * s.h / lat.dp) * (1 + 1e-9);
  size_t missing = 0;
  int64_t i[3];
  for (int64_t k = 0; k < lat.size(); ++k) {
    if (occ[k] != 1) continue;
    lat.unindex(k, i);
    const int64_t rz = lat.dim == 3 ? r : 0;
    for (int64_t c = -rz; c <= rz; ++c)
      for (int64_t b = -r; b <= r; ++b)
        for (int64_t a = -r; a <= r; ++a) {
          if (static_cast<double>(a * a + b * b + c * c) > r2) continue;
          int64_t j[3] = {i[0] + a, i[1] + b, i[2] + c};
          if (!lat.wrap(j) || occ[lat.index(j)] == 0) ++missing;
        }
  }
  return missing;
}

// Every wall particle has a fluid particle within `layers` dp.
size_t walls_without_fluid(const ParticleSample& s, const std::vector<uint8_t>& occ) {
  const Lattice& lat = s.lattice;
  const int64_t r = s.layers;
  size_t lonely = 0;
  int64_t i[3];
  for (int64_t k = 0; k < lat.size(); ++k) {
    if (occ[k] != 2) continue;
    lat.unindex(k, i);
    bool found = false;
    const int64_t rz = lat.dim == 3 ? r : 0;
    for (int64_t c = -rz; c <= rz && !found; ++c)
      for (int64_t b = -r; b <= r && !found; ++b)
        for (int64_t a = -r; a <= r && !found; ++a) {
          if (a * a + b * b + c * c > r * r) continue;
          int64_t j[3] = {i[0] + a, i[1] + b, i[2] + c};
          found = lat.wrap(j) && occ[lat.index(j)] == 1;
        }
    lonely += !found;
  }
  return lonely;
}

}  // namespace

TEST(MeshGeo, DiscArraysSampleTheirPorosityWithinOnePercent) {
  // At 40 particles per cell side. c = 0.5 shows that what remains is lattice sampling: its sampled
  // porosity is 1.5 % off (812 lattice points in a disc of area 800 dp^2), exactly what an exact
  // classification of the lattice gives.
  const double dp = 1e-3 / 40;
  for (const auto& [lattice, c] : std::vector<std::pair<std::string, double>>{
           {"square", 0.2}, {"square", 0.4}, {"hexagonal", 0.3}, {"square", 0.5}}) {
    TempDir dir("mesh");
    const gen::Pack cell = array_cell(lattice, c, dp);
    const MeshReport r = mesh_geo_text(dir, geo_of(cell), dp);
    const double exact = 1 - c;
    std::printf("  %s array, solid fraction %.2f: sampled porosity %.5f, exact %.5f (error %+.3f %%)\n",
                lattice.c_str(), c, r.sample.porosity_sampled, exact, 100 * (r.sample.porosity_sampled / exact - 1));
    EXPECT_EQ(r.sample.fluid_count(), exact_fluid_points(cell, dp)) << lattice << " c = " << c;
    if (c < 0.5) {
      EXPECT_LT(relative_error(r.sample.porosity_sampled, exact), 0.01) << lattice << " c = " << c;
    }
    EXPECT_NEAR(r.sample.porosity_geometry, exact, 1e-9) << "the CAD area is exact";
    EXPECT_TRUE(r.sample.lattice.periodic[0] && r.sample.lattice.periodic[1]);
  }
}

TEST(MeshGeo, SphereArraySamplesItsPorosityWithinOnePercent) {
  TempDir dir("mesh");
  const MeshReport r = mesh_geo_text(dir, geo_of(array_cell("sc", 0.3)), 1e-3 / 40);
  std::printf(
      "  simple cubic array, solid fraction 0.30: sampled porosity %.5f (error %+.3f %%), %zu + %zu particles, %.2f "
      "s\n",
      r.sample.porosity_sampled, 100 * (r.sample.porosity_sampled / 0.7 - 1), r.sample.fluid_count(),
      r.sample.wall_count(), r.seconds_mesh + r.seconds_sample);
  EXPECT_EQ(r.dim, 3);
  EXPECT_LT(relative_error(r.sample.porosity_sampled, 0.7), 0.01);
  EXPECT_EQ(r.foam.patches.size(), 7u) << "six sides and the grains";
}

TEST(MeshGeo, WallNormalsOnADiscAreRadial) {
  TempDir dir("mesh");
  const gen::Pack cell = array_cell("square", 0.3);
  const double R = cell.grains[0].r, dp = 1e-3 / 40;
  const MeshReport r = mesh_geo_text(dir, geo_of(cell), dp);
  const Particles p = read_particles(dir.path() / "out");
  double worst_angle = 0, worst_distance = 0;
  size_t walls = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != 1) continue;
    ++walls;
    const double dx = p.x[i][0] - 0.5e-3, dy = p.x[i][1] - 0.5e-3, rr = std::hypot(dx, dy);
    const double cosine = (dx * p.normal[i][0] + dy * p.normal[i][1]) / rr;
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, cosine)) * 180 / M_PI);
    worst_distance = std::max(worst_distance, std::abs(p.distance[i] - (R - rr)));
  }
  std::printf("  %zu wall particles: largest normal angle error %.2e degrees, largest distance error %.2e dp\n", walls,
              worst_angle, worst_distance / dp);
  ASSERT_GT(walls, 100u);
  EXPECT_LT(worst_angle, 5.0);
  EXPECT_LT(worst_distance, 1e-3 * dp);
  EXPECT_EQ(r.sample.mesh_normals, 0u) << "every normal came from the CAD";
}

TEST(MeshGeo, BuiltInKernelDiscHasRadialNormalsToo) {
  TempDir dir("mesh");
  const std::string geo = R"(// built-in kernel: a square with a circular hole
lc = 5e-5;
Point(1) = {0, 0, 0, lc}; Point(2) = {1e-3, 0, 0, lc}; Point(3) = {1e-3, 1e-3, 0, lc}; Point(4) = {0, 1e-3, 0, lc};
Point(5) = {5e-4, 5e-4, 0, lc}; Point(6) = {7.5e-4, 5e-4, 0, lc}; Point(7) = {2.5e-4, 5e-4, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6};
Plane Surface(1) = {1, 2};
Physical Surface("fluid") = {1};
Physical Curve("grain") = {5, 6};
)";
  const double dp = 2.5e-5;
  const MeshReport r = mesh_geo_text(dir, geo, dp);
  EXPECT_EQ(r.kernel, "built-in");
  const Particles p = read_particles(dir.path() / "out");
  double worst = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != 1 || r.sample.walls[p.group[i]].name != "grain") continue;
    const double dx = p.x[i][0] - 5e-4, dy = p.x[i][1] - 5e-4;
    worst = std::max(worst, std::acos(std::min(1.0, (dx * p.normal[i][0] + dy * p.normal[i][1]) / std::hypot(dx, dy))));
  }
  std::printf("  built-in kernel disc: largest normal angle error %.2e degrees, %zu normals from the mesh\n",
              worst * 180 / M_PI, r.sample.mesh_normals);
  EXPECT_LT(worst * 180 / M_PI, 5.0);
  EXPECT_LT(relative_error(r.sample.porosity_sampled, 1 - M_PI * 0.0625), 0.01);
}

TEST(MeshGeo, EveryFluidParticleHasFullKernelSupport) {
  for (const bool periodic : {true, false}) {
    TempDir dir("mesh");
    const MeshReport r = mesh_geo_text(dir, geo_of(random_rock(periodic)), 2e-5);
    const Particles p = read_particles(dir.path() / "out");
    const std::vector<uint8_t> occ = occupancy(r.sample, p);
    EXPECT_EQ(missing_support(r.sample, occ), 0u) << (periodic ? "periodic" : "closed box");
    EXPECT_EQ(walls_without_fluid(r.sample, occ), 0u) << "wall particles deeper than the support";
    double deepest = 0;
    for (size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 1) deepest = std::max(deepest, p.distance[i]);
    EXPECT_LE(deepest, r.sample.layers * 2e-5 * (1 + 1e-9));
    std::printf("  %s rock: %zu fluid, %zu wall particles, deepest wall %.3f dp\n", periodic ? "periodic" : "walled",
                r.sample.fluid_count(), r.sample.wall_count(), deepest / 2e-5);
  }
}

TEST(MeshGeo, NoFluidParticleInsideAGrainAndNoWallOutside) {
  TempDir dir("mesh");
  const gen::Pack rock = random_rock(true);
  const MeshReport r = mesh_geo_text(dir, geo_of(rock), 2e-5);
  const Particles p = read_particles(dir.path() / "out");
  const std::vector<gen::Grain> grains = with_images(rock);
  size_t fluid_in = 0, wall_out = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    bool in = false;
    for (const auto& g : grains) in = in || std::hypot(p.x[i][0] - g.c[0], p.x[i][1] - g.c[1]) < g.r;
    fluid_in += p.kind[i] == 0 && in;
    wall_out += p.kind[i] == 1 && !in;
  }
  EXPECT_EQ(fluid_in, 0u);
  EXPECT_EQ(wall_out, 0u) << "a periodic rock has walls only inside grains";
  EXPECT_LT(relative_error(r.sample.porosity_sampled, 0.6), 0.01) << "the generated porosity, sampled";
}
