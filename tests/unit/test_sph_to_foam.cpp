// sphToFoam end to end in-process: an SPH output on a block mesh gives the expected files and values,
// and damaged inputs leave the case as it was (no partial time directory, no staging left behind).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "foam_reader.hpp"
#include "io/io_error.hpp"
#include "io/vtu.hpp"
#include "sph_to_foam.hpp"
#include "support/block_poly_mesh.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using namespace porosph::foam;
using porosph::test::TempDir;
namespace fs = std::filesystem;

namespace {

constexpr double kDp = 0.01;

// 2D particles over [0, 1] x [-0.04, 0.54]: fluid in [0, 1] x [0, 0.5], wall rows outside it.
// velocity (u(y), 0, 0) with u = 0.1 + 2 y, pressure 500 + 100 x, phase 1 where x > 0.5.
VtuData particles() {
  VtuData d;
  std::vector<double> vel, rho, p, mass, conc, c;
  std::vector<int32_t> phase, kind;
  for (int j = -4; j < 54; ++j)
    for (int i = 0; i < 100; ++i) {
      const double x = (i + 0.5) * kDp, y = (j + 0.5) * kDp;
      d.points.insert(d.points.end(), {x, y, 0.0});
      const bool wall = j < 0 || j >= 50;
      vel.insert(vel.end(), {wall ? 0.0 : 0.1 + 2 * y, 0.0, 0.0});
      rho.push_back(1000);
      p.push_back(500 + 100 * x);
      mass.push_back(1000 * kDp * kDp);
      phase.push_back(x > 0.5 ? 1 : 0);
      kind.push_back(wall ? 1 : 0);
      conc.push_back(x * x);
      c.push_back(7);
    }
  d.arrays = {make_vtu_array("velocity", 3, vel),  make_vtu_array("density", 1, rho), make_vtu_array("pressure", 1, p),
              make_vtu_array("mass", 1, mass),     make_vtu_array("phase", 1, phase), make_vtu_array("kind", 1, kind),
              make_vtu_array("C.tracer", 1, conc), make_vtu_array("C", 1, c)};
  return d;
}

struct Converted {
  TempDir dir{"sph2foam"};
  fs::path foam_case = dir.path() / "foam";
  fs::path vtu = dir.path() / "particles_0003.vtu";
  Converted() {
    test::BlockMeshSpec spec;
    spec.cells = {20, 10, 1};
    spec.hi = {1, 0.5, 0.05};
    test::write_block_poly_mesh(foam_case, spec);
    write_vtu(vtu, particles());
  }
  ConvertOptions options() const {
    ConvertOptions o;
    o.sph = vtu;
    o.foam_case = foam_case;
    o.time = 0.25;
    return o;
  }
};

// Moves the reader past the keyword `key` at the top level of a field file.
void seek(FoamReader& r, const std::string& key) {
  while (!r.at_end()) {
    const char c = r.peek_char();
    if (c == ';')
      r.expect(';');
    else if (c == '[' || c == '(' || c == '{')
      r.skip_value();
    else if (r.word() == key)
      return;
  }
  r.fail("no " + key);
}

// internalField of a field file written by sphToFoam.
std::vector<Vec3> read_vectors(const fs::path& file) {
  FoamReader r(file);
  seek(r, "internalField");
  EXPECT_EQ(r.word(), "nonuniform");
  EXPECT_EQ(r.word(), "List<vector>");
  return r.vector_list();
}
std::vector<double> read_scalars(const fs::path& file) {
  FoamReader r(file);
  seek(r, "internalField");
  r.word();
  r.word();
  std::vector<double> out(r.list_size());
  r.expect('(');
  for (double& v : out) v = r.scalar();
  return out;
}

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Nothing but the mesh (and what was there before) is in the case directory.
void expect_untouched(const fs::path& foam_case, const std::vector<std::string>& allowed) {
  for (const auto& e : fs::directory_iterator(foam_case)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "constant" || std::find(allowed.begin(), allowed.end(), n) != allowed.end()) << n;
  }
}

}  // namespace

TEST(SphToFoam, WritesTheFieldsOfATime) {
  Converted s;
  ConvertOptions o = s.options();
  o.include_walls = false;  // the analytic check below is of the fluid particles' field
  const ConvertReport r = sph_to_foam(o);
  EXPECT_EQ(r.directory, s.foam_case / "0.25");
  EXPECT_EQ(r.dim, 2);
  EXPECT_DOUBLE_EQ(r.dp, kDp);
  EXPECT_DOUBLE_EQ(r.h, 2 * kDp);
  EXPECT_EQ(r.particles, 5000u);
  EXPECT_EQ(r.fallback_cells, 0u);
  EXPECT_EQ(r.fields, (std::vector<std::string>{"U", "p", "rho", "alpha.phase0", "alpha.phase1", "tracer"}));
  ASSERT_EQ(r.warnings.size(), 1u);  // the array named C
  EXPECT_NE(r.warnings[0].find("'C' skipped"), std::string::npos) << r.warnings[0];

  // U = 0.1 + 2 y is linear: exact up to the cut kernel next to the walls, where the bound is
  // 2h |du/dy| (a convex combination of values within 2h).
  const auto U = read_vectors(r.directory / "U");
  ASSERT_EQ(U.size(), 200u);
  for (size_t c = 0; c < U.size(); ++c) {
    const double y = (c / 20 + 0.5) * 0.05;
    const bool near_wall = y < 2 * r.h || y > 0.5 - 2 * r.h;
    EXPECT_NEAR(U[c][0], 0.1 + 2 * y, near_wall ? 2 * r.h * 2 : 1e-10) << c;
    EXPECT_EQ(U[c][1], 0.0);
  }
  const auto p = read_scalars(r.directory / "p");
  const auto a0 = read_scalars(r.directory / "alpha.phase0");
  const auto a1 = read_scalars(r.directory / "alpha.phase1");
  for (size_t c = 0; c < p.size(); ++c) {
    const double x = (c % 20 + 0.5) * 0.05;
    EXPECT_NEAR(p[c], (500 + 100 * x) / 1000, x < 2 * r.h || x > 1 - 2 * r.h ? 2 * r.h * 0.1 : 1e-10);
    EXPECT_NEAR(a0[c] + a1[c], 1.0, 1e-14);
  }
  const std::string ptext = contents(r.directory / "p");
  EXPECT_NE(ptext.find("dimensions      [0 2 -2 0 0 0 0];"), std::string::npos);
  EXPECT_NE(ptext.find("kinematic"), std::string::npos);
  EXPECT_NE(contents(r.directory / "U").find("ymin\n    {\n        type            noSlip;"), std::string::npos);
  EXPECT_NE(contents(r.directory / "U").find("zmin\n    {\n        type            empty;"), std::string::npos);
  const std::string t = contents(r.directory / "uniform" / "time");
  EXPECT_NE(t.find("value           0.25;"), std::string::npos) << t;
  EXPECT_NE(t.find("name            \"0.25\";"), std::string::npos) << t;
  expect_untouched(s.foam_case, {"0.25"});
}

TEST(SphToFoam, WallParticlesEnterTheFlowFieldsOnly) {
  Converted s;
  const ConvertReport with = sph_to_foam(s.options());  // the default: U, p, rho from walls too
  EXPECT_EQ(with.wall_particles, 800u);
  ConvertOptions o = s.options();
  o.include_walls = false;
  o.output = "fluid";
  sph_to_foam(o);
  const auto u_walls = read_vectors(with.directory / "U"), u_fluid = read_vectors(s.foam_case / "fluid" / "U");
  // the cell next to the ymin wall sees the walls' u = 0 and so a smaller velocity; a central one does not
  EXPECT_LT(u_walls[10][0], u_fluid[10][0] - 1e-4);
  EXPECT_NEAR(u_walls[20 * 5 + 10][0], u_fluid[20 * 5 + 10][0], 1e-12);
  // phase fractions ignore the walls in both
  EXPECT_EQ(read_scalars(with.directory / "alpha.phase0"), read_scalars(s.foam_case / "fluid" / "alpha.phase0"));
}

TEST(SphToFoam, OptionsChooseFieldsNamesAndUnits) {
  Converted s;
  ConvertOptions o = s.options();
  o.fields = {"p", "alpha.oil", "conc=C", "sphSupport"};
  o.phase_names = {"water", "oil"};
  o.pressure = "dynamic";
  o.output = "7";
  const ConvertReport r = sph_to_foam(o);
  EXPECT_EQ(r.fields, (std::vector<std::string>{"p", "alpha.oil", "conc", "sphSupport"}));
  EXPECT_NE(contents(s.foam_case / "7" / "p").find("[1 -1 -2 0 0 0 0]"), std::string::npos);
  EXPECT_NEAR(read_scalars(s.foam_case / "7" / "conc")[0], 7.0, 1e-12);
  const auto support = read_scalars(s.foam_case / "7" / "sphSupport");
  EXPECT_NEAR(support[20 * 5 + 10], 1.0, 0.01);  // an interior cell

  o.fields = {"C"};
  o.output = "8";
  EXPECT_THROW(sph_to_foam(o), InputError);
  o.fields = {"nothing"};
  EXPECT_THROW(sph_to_foam(o), InputError);
  o.fields = {"alpha.gas"};
  EXPECT_THROW(sph_to_foam(o), InputError);
  expect_untouched(s.foam_case, {"7"});
}

TEST(SphToFoam, DamagedVtuLeavesNothingBehind) {
  Converted s;
  const std::string good = contents(s.vtu);
  std::ofstream(s.vtu, std::ios::trunc) << good.substr(0, good.size() / 2);  // cut short
  try {
    sph_to_foam(s.options());
    FAIL() << "a truncated VTU was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(s.vtu.string()), std::string::npos) << e.what();
  }
  expect_untouched(s.foam_case, {});
}

TEST(SphToFoam, DamagedPolyMeshLeavesNothingBehind) {
  Converted s;
  const fs::path neighbour = s.foam_case / "constant" / "polyMesh" / "neighbour";
  std::string text = contents(neighbour);
  text.resize(text.size() - 40);  // the list loses its end
  std::ofstream(neighbour, std::ios::trunc) << text;
  try {
    sph_to_foam(s.options());
    FAIL() << "a damaged neighbour file was accepted";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(neighbour.string()), std::string::npos) << e.what();
  }
  expect_untouched(s.foam_case, {});
}

TEST(SphToFoam, AnExistingTimeIsKeptUnlessOverwriting) {
  Converted s;
  fs::create_directories(s.foam_case / "0.25");
  std::ofstream(s.foam_case / "0.25" / "U") << "old";
  EXPECT_THROW(sph_to_foam(s.options()), IoError);
  EXPECT_EQ(contents(s.foam_case / "0.25" / "U"), "old");

  // overwriting, but the conversion fails: the old directory stays as it was
  ConvertOptions o = s.options();
  o.overwrite = true;
  o.fields = {"U", "nothing"};
  EXPECT_THROW(sph_to_foam(o), InputError);
  EXPECT_EQ(contents(s.foam_case / "0.25" / "U"), "old");

  o.fields = {"U"};
  sph_to_foam(o);
  EXPECT_EQ(read_vectors(s.foam_case / "0.25" / "U").size(), 200u);
  expect_untouched(s.foam_case, {"0.25"});
}
