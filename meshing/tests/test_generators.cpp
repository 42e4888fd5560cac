// Porous-rock generators: porosity on target, reproducible for a seed, grains apart by the minimum gap,
// arrays at their solid fraction, impossible requests refused, and the .geo they write.
#include <gtest/gtest.h>

#include <cmath>

#include "generators/geo_writer.hpp"
#include "generators/grain_arrays.hpp"
#include "generators/grain_pack.hpp"
#include "generators/grain_placement.hpp"

using namespace porosph::meshing::gen;

namespace {

RandomPackOptions rock2d() {
  RandomPackOptions o;
  o.dim = 2;
  o.size[0] = 2e-3;
  o.size[1] = 1e-3;
  o.periodic[0] = o.periodic[1] = true;
  o.porosity = 0.55;
  o.r_min = 6e-5;
  o.r_max = 1.5e-4;
  o.min_gap = 4e-5;
  o.seed = 7;
  return o;
}

// Smallest surface-to-surface gap between two grains (periodic images included), and whether every
// grain keeps its margin from the periodic sides.
double smallest_gap(const Pack& p) {
  double worst = 1e300;
  for (size_t i = 0; i < p.grains.size(); ++i)
    for (size_t j = i + 1; j < p.grains.size(); ++j) {
      double s = 0;
      for (int d = 0; d < p.dim; ++d) {
        double u = p.grains[i].c[d] - p.grains[j].c[d];
        const double len = p.max[d] - p.min[d];
        if (p.periodic[d]) u -= len * std::round(u / len);
        s += u * u;
      }
      worst = std::min(worst, std::sqrt(s) - p.grains[i].r - p.grains[j].r);
    }
  return worst;
}

}  // namespace

TEST(Generators, RandomPackHitsItsPorosityAndIsReproducible) {
  const RandomPackOptions o = rock2d();
  const Pack a = random_pack(o), b = random_pack(o);
  EXPECT_NEAR(a.porosity(), o.porosity, 0.01 * o.porosity);
  EXPECT_NEAR(a.porosity(), o.porosity, 1e-9) << "radii are scaled to meet the target exactly";
  ASSERT_EQ(a.grains.size(), b.grains.size());
  for (size_t i = 0; i < a.grains.size(); ++i) {
    for (int d = 0; d < 3; ++d) EXPECT_EQ(a.grains[i].c[d], b.grains[i].c[d]) << "grain " << i;
    EXPECT_EQ(a.grains[i].r, b.grains[i].r);
  }
  RandomPackOptions other = o;
  other.seed = 8;
  const Pack c = random_pack(other);
  EXPECT_NE(c.grains.front().c[0], a.grains.front().c[0]) << "another seed, another rock";
  EXPECT_GE(smallest_gap(a), o.min_gap * (1 - 1e-9));
  for (const Grain& g : a.grains)
    for (int d = 0; d < 2; ++d) {
      const double s = std::min(g.c[d], o.size[d] - g.c[d]);
      EXPECT_GE(std::abs(s - g.r), side_margin(PlacementBox{2, {}, {}, o.min_gap}, g.r) * (1 - 1e-9))
          << "a grain grazes a periodic side";
    }
}

TEST(Generators, DensePacksAreRearrangedUntilNoGrainsOverlap) {
  RandomPackOptions o = rock2d();
  o.porosity = 0.33;  // beyond random sequential addition (it jams near 45 % here)
  o.r_min = 4e-5;
  o.min_gap = 1e-5;
  const Pack p = random_pack(o);
  EXPECT_NEAR(p.porosity(), 0.33, 1e-9);
  EXPECT_GE(smallest_gap(p), o.min_gap * (1 - 1e-9));
}

TEST(Generators, RandomSpheresIn3D) {
  RandomPackOptions o;
  o.dim = 3;
  o.size[0] = o.size[1] = o.size[2] = 1e-3;
  o.porosity = 0.7;
  o.r_min = 1e-4;
  o.r_max = 2e-4;
  o.min_gap = 2e-5;
  o.seed = 3;
  const Pack p = random_pack(o);  // not periodic: every sphere stays min_gap inside the box
  EXPECT_NEAR(p.porosity(), 0.7, 0.007);
  EXPECT_GE(smallest_gap(p), o.min_gap * (1 - 1e-9));
  for (const Grain& g : p.grains)
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(g.c[d] - g.r, o.min_gap * (1 - 1e-9));
      EXPECT_LE(g.c[d] + g.r, o.size[d] - o.min_gap * (1 - 1e-9));
    }
}

TEST(Generators, GradedPackRunsFromOnePorosityToTheOther) {
  GradedPackOptions g;
  g.base = rock2d();
  g.base.size[0] = 4e-3;
  g.base.periodic[0] = false;
  g.base.r_min = 4e-5;
  g.base.min_gap = 1e-5;
  g.porosity_from = 0.3;
  g.porosity_to = 0.6;
  g.bins = 8;
  const Pack p = graded_pack(g);
  EXPECT_NEAR(p.porosity(), 0.45, 0.0045) << "mean of the profile";
  const double len = g.base.size[0];
  const double low = p.slab_porosity(0, 0, 0.25 * len), high = p.slab_porosity(0, 0.75 * len, len);
  EXPECT_LT(low, 0.40) << "dense end";
  EXPECT_GT(high, 0.53) << "open end";
  for (int b = 0; b + 1 < 4; ++b)
    EXPECT_LT(p.slab_porosity(0, b * len / 4, (b + 1) * len / 4),
              p.slab_porosity(0, (b + 1) * len / 4, (b + 2) * len / 4))
        << "the profile rises from quarter " << b;
  EXPECT_THROW(
      [&] {
        GradedPackOptions bad = g;
        bad.base.periodic[0] = true;
        graded_pack(bad);
      }(),
      GeneratorError);
}

TEST(Generators, ArraysHaveTheirSolidFraction) {
  for (const auto& [name, c] : std::vector<std::pair<std::string, double>>{
           {"square", 0.2}, {"hexagonal", 0.5}, {"sc", 0.3}, {"bcc", 0.4}, {"fcc", 0.6}}) {
    ArrayOptions o;
    o.lattice = parse_array_lattice(name);
    o.solid_fraction = c;
    o.cell = 1e-3;
    const Pack p = regular_array(o);
    EXPECT_NEAR(1 - p.porosity(), c, 1e-12) << name;
  }
  // A channel of 3 hexagonal cells, walls along y: grains cut by the walls are counted in part.
  ArrayOptions o;
  o.lattice = ArrayLattice::hexagonal;
  o.solid_fraction = 0.3;
  o.cell = 1e-3;
  o.cells[0] = 3;
  o.periodic[0] = false;
  const Pack p = regular_array(o);
  EXPECT_NEAR(1 - p.porosity(), 0.3, 1e-6);
  const Pack sq = regular_array(ArrayOptions{ArrayLattice::square, 0.2, 1e-3, {1, 1, 1}, {true, true, true}});
  ASSERT_EQ(sq.grains.size(), 1u);
  EXPECT_NEAR(sq.grains[0].r, 1e-3 * std::sqrt(0.2 / M_PI), 1e-15);
}

TEST(Generators, ImpossibleRequestsAreRefused) {
  RandomPackOptions o = rock2d();
  o.porosity = 0.1;  // 90 % discs with gaps: no 2D arrangement does that
  EXPECT_THROW(random_pack(o), GeneratorError);
  o = rock2d();
  o.r_min = 2e-4;
  o.r_max = 1e-4;
  EXPECT_THROW(random_pack(o), GeneratorError);
  o = rock2d();
  o.porosity = 1.2;
  EXPECT_THROW(random_pack(o), GeneratorError);
  ArrayOptions a;
  a.solid_fraction = 0.8;  // square discs touch at pi/4
  EXPECT_THROW(regular_array(a), GeneratorError);
  EXPECT_THROW(parse_array_lattice("triangular"), GeneratorError);
  try {
    o = rock2d();
    o.porosity = 0.1;
    random_pack(o);
  } catch (const GeneratorError& e) {
    EXPECT_NE(std::string(e.what()).find("raise the porosity"), std::string::npos) << e.what();
  }
}

TEST(Generators, GeoTextNamesTheRegionsAndPeriodicSides) {
  const Pack p = random_pack(rock2d());
  const std::string geo = geo_text(p, GeoOptions{"test", 1e-5});
  for (const char* part : {"SetFactory(\"OpenCASCADE\");", "Physical Surface(\"fluid\")", "Physical Curve(\"grains\")",
                           "Physical Curve(\"left\")", "Physical Curve(\"top\")", "Periodic Curve{ right(j) }",
                           "Periodic Curve{ top(j) }", "DefineConstant[ lc = {1.0000000000000001e-05"})
    EXPECT_NE(geo.find(part), std::string::npos) << "'" << part << "' missing";
  EXPECT_GT(std::count(geo.begin(), geo.end(), '\n'), static_cast<long>(p.grains.size()));
}
