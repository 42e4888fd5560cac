// Named boundaries become wall groups a case loads; open boundaries get no walls; the OpenFOAM mesh has
// the fluid cells and one patch per group; warnings name small features and narrow throats;
// -setnumber reaches the .geo's parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "case/case_config.hpp"
#include "case/particle_builder.hpp"
#include "mesh_test_support.hpp"

using namespace porosph::meshing;
using namespace porosph::meshing::test;
using porosph::test::TempDir;

namespace {

// A channel 2 x 1 mm around one grain: a piston on the left, an outlet on the right, walls elsewhere.
const char* kChannel = R"(SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 2e-3, 1e-3};
Disk(2) = {1e-3, 5e-4, 0, 2e-4};
f() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; };
Physical Surface("fluid") = {f()};
e = 1e-6;
left() = Curve In BoundingBox{-e, -e, -e, e, 1e-3 + e, e};
right() = Curve In BoundingBox{2e-3 - e, -e, -e, 2e-3 + e, 1e-3 + e, e};
bottom() = Curve In BoundingBox{-e, -e, -e, 2e-3 + e, e, e};
top() = Curve In BoundingBox{-e, 1e-3 - e, -e, 2e-3 + e, 1e-3 + e, e};
Physical Curve("piston") = {left()};
Physical Curve("outlet") = {right()};
Physical Curve("walls") = {bottom(), top()};
)";

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool has(const std::vector<std::string>& lines, const std::string& a, const std::string& b) {
  for (const auto& l : lines)
    if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(MeshGeoGroups, NamedBoundariesBecomeWallGroupsThatACaseLoads) {
  TempDir dir("mesh");
  const double dp = 2.5e-5;
  const MeshReport r = mesh_geo_text(dir, kChannel, dp);
  std::map<std::string, size_t> count;
  for (const auto& w : r.sample.walls) count[w.name] = w.size();
  ASSERT_EQ(count.size(), 2u) << "piston, and walls (the grain is unnamed, so it joins 'walls')";
  EXPECT_GT(count["piston"], 0u);
  EXPECT_GT(count["walls"], 0u);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "wall_piston.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "wall_walls.vtu"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "wall_outlet.vtu")) << "an outlet is open";
  const Particles p = read_particles(dir.path() / "out");
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_FALSE(p.x[i][0] > 2e-3 && p.x[i][1] > 0 && p.x[i][1] < 1e-3) << "a particle beyond the outlet";
    if (p.kind[i] == 1 && r.sample.walls[p.group[i]].name == "piston") {
      EXPECT_LT(p.x[i][0], 0.0) << "piston particles lie behind the left side";
      if (p.x[i][1] > 0 && p.x[i][1] < 1e-3) {
        EXPECT_NEAR(p.normal[i][0], 1.0, 1e-9) << "away from the corners";
      }
    }
  }
  EXPECT_EQ(r.sample.layers, 4);
  EXPECT_NEAR(r.sample.lattice.origin[0], -4 * dp, 1e-15) << "room for the piston's layers";

  // The snippet plus a phase and a time is a case the solver reads; it loads every particle.
  std::string text = "[case]\ndimension = 2\n" + read_text(dir.path() / "out" / "case-snippet.toml") +
                     "\n[[phases]]\nname = \"water\"\nrho0 = 1000.0\nc0 = 1.0\nnu = 1e-6\n\n[time]\nend = 0.0\n";
  const size_t at = text.find("name = \"piston\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(text.find("velocity = [0.0, 0.0]", at), 22, "velocity = [1e-3, 0.0]");
  std::ofstream(dir.path() / "out" / "case.toml") << text;
  const porosph::CaseConfig c = porosph::read_case(dir.path() / "out");
  const porosph::ParticleSet ps = porosph::build_particles(c);
  EXPECT_EQ(ps.count(porosph::Kind::fluid), r.sample.fluid_count());
  EXPECT_EQ(ps.count(porosph::Kind::wall), r.sample.wall_count());
  ASSERT_EQ(c.physics.groups.size(), 2u);
  EXPECT_EQ(c.physics.groups[0].name, "piston");
  EXPECT_DOUBLE_EQ(c.physics.groups[0].velocity[0], 1e-3);
}

TEST(MeshGeoGroups, OpenFoamMeshHoldsTheFluidCellsAndOnePatchPerGroup) {
  TempDir dir("mesh");
  const MeshReport r = mesh_geo_text(dir, kChannel, 2.5e-5, "channel.geo");
  ASSERT_EQ(r.foam_file, "channel.msh");
  const std::string msh = read_text(dir.path() / "out" / "channel.msh");
  EXPECT_EQ(msh.rfind("$MeshFormat\n2.2 0 8\n", 0), 0u) << "ASCII msh 2.2";
  for (const char* name : {"3 1 \"fluid\"", "\"frontAndBack\"", "\"piston\"", "\"outlet\"", "\"walls\""})
    EXPECT_NE(msh.find(name), std::string::npos) << name;
  // Count elements by type: prisms (6) are the extruded triangles, quadrangles (3) the swept boundary.
  std::istringstream in(msh.substr(msh.find("$Elements")));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  const size_t n = std::stoul(line);
  std::map<int, size_t> by_type;
  for (size_t i = 0; i < n && std::getline(in, line); ++i) {
    std::istringstream l(line);
    int id, type;
    l >> id >> type;
    ++by_type[type];
  }
  EXPECT_EQ(by_type[6] + by_type[5], r.cells);
  EXPECT_EQ(by_type[2], 2 * by_type[6]) << "front and back of each prism";
  EXPECT_EQ(by_type[3], 2 * by_type[5] + r.facets) << "front and back of each hexahedron, and the boundary";
  EXPECT_GT(r.foam.thickness, 0);
  EXPECT_EQ(r.foam.patches, (std::vector<std::string>{"frontAndBack", "outlet", "piston", "walls"}));
}

TEST(MeshGeoGroups, WarnsAboutFeaturesSmallerThanDpAndNarrowThroats) {
  TempDir dir("mesh");
  const double dp = 2.5e-5;  // 2h = 4 dp = 1e-4
  const std::string geo = R"(SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1e-3, 1e-3};
Disk(2) = {2e-4, 2e-4, 0, 7.5e-6};          // 0.6 dp across
Disk(3) = {3.25e-4, 7e-4, 0, 1.5e-4};
Disk(4) = {6.75e-4, 7e-4, 0, 1.5e-4};       // 2 dp from disc 3
f() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2:4}; Delete; };
Physical Surface("fluid") = {f()};
)";
  const MeshReport r = mesh_geo_text(dir, geo, dp);
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  EXPECT_TRUE(has(r.warnings, "smaller than dp", "(0.0002, 0.0002)")) << "the tiny grain, by its place";
  EXPECT_TRUE(has(r.warnings, "pore throat 2.0", "(0.0005, 0.0007)")) << "the throat between the grains";
  EXPECT_TRUE(has(r.warnings, "narrower than the kernel support 2h = 4.00 dp", "rock.geo"));
  EXPECT_TRUE(has(r.warnings, "solid 0.", "fluid on both sides")) << "the tiny grain is thin too";
  EXPECT_EQ(r.warnings.size(), 3u) << "one warning per place";
}

TEST(MeshGeoGroups, SetNumberReachesTheGeoParameters) {
  const std::string geo = R"(SetFactory("OpenCASCADE");
DefineConstant[ r = {1e-4, Name "grain radius"} ];
Rectangle(1) = {0, 0, 0, 1e-3, 1e-3};
Disk(2) = {5e-4, 5e-4, 0, r};
f() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; };
Physical Surface("fluid") = {f()};
)";
  for (const double r : {1e-4, 3e-4}) {
    TempDir dir("mesh");
    MeshRunOptions o;
    o.set_numbers = {{"r", r}};
    o.foam = false;
    const MeshReport rep = mesh_geo_text(dir, geo, 2.5e-5, "rock.geo", o);
    EXPECT_NEAR(rep.sample.porosity_geometry, 1 - M_PI * r * r / 1e-6, 1e-9) << "r = " << r;
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "rock.msh"));
  }
}

TEST(MeshGeoGroups, SphereInABoxWithWallsIn3D) {
  TempDir dir("mesh");
  const std::string geo = R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 6e-4, 6e-4, 6e-4};
Sphere(2) = {3e-4, 3e-4, 3e-4, 1.5e-4};
f() = BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; };
Physical Volume("fluid") = {f()};
e = 1e-6;
Physical Surface("grain") = Surface In BoundingBox{1.5e-4 - e, 1.5e-4 - e, 1.5e-4 - e, 4.5e-4 + e, 4.5e-4 + e, 4.5e-4 + e};
)";
  const double dp = 3e-5;
  const MeshReport r = mesh_geo_text(dir, geo, dp);
  ASSERT_EQ(r.dim, 3);
  const Particles p = read_particles(dir.path() / "out");
  const std::vector<uint8_t> occ = occupancy(r.sample, p);
  double worst = 0;
  size_t fluid_in = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const double d[3] = {p.x[i][0] - 3e-4, p.x[i][1] - 3e-4, p.x[i][2] - 3e-4};
    const double rr = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    fluid_in += p.kind[i] == 0 && rr < 1.5e-4;
    if (p.kind[i] == 1 && r.sample.walls[p.group[i]].name == "grain")
      worst = std::max(worst, std::acos(std::min(
                                  1.0, (d[0] * p.normal[i][0] + d[1] * p.normal[i][1] + d[2] * p.normal[i][2]) / rr)));
  }
  std::printf("  sphere in a walled box: largest normal angle error %.2e degrees\n", worst * 180 / M_PI);
  EXPECT_EQ(fluid_in, 0u);
  EXPECT_LT(worst * 180 / M_PI, 5.0);
  std::map<std::string, size_t> groups;
  for (const auto& w : r.sample.walls) groups[w.name] = w.size();
  EXPECT_EQ(groups.size(), 7u) << "the grain and the six box sides (xmin ... zmax)";
  EXPECT_GT(groups["zmax"], 0u);
  EXPECT_EQ(occ.size(), static_cast<size_t>(r.sample.lattice.size()));
}
