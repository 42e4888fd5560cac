// The porosph-mesh command line: each bad input gives its documented error (exit code 3, a message
// naming the file and gmsh's words) and leaves the output directory as it was; usage errors exit 2;
// generate + mesh works end to end. Each case runs the executable: after a .geo syntax error gmsh 4.8
// cannot parse another file in the same process.
#include <gtest/gtest.h>

#include <fstream>

#include "mesh_test_support.hpp"

using namespace porosph::meshing::test;
using porosph::test::TempDir;

namespace {

const char* kGood = R"(SetFactory("OpenCASCADE");
Rectangle(1) = {0, 0, 0, 1, 1};
Disk(2) = {0.5, 0.5, 0, 0.2};
f() = BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; Delete; };
Physical Surface("fluid") = {f()};
)";

// Runs `porosph-mesh rock.geo ARGS -o out` on the text and checks the exit code and message parts.
CliResult expect_failure(const std::string& geo_text, const std::string& args, int code,
                         const std::vector<std::string>& parts) {
  TempDir dir("meshcli");
  dir.write("rock.geo", geo_text);
  dir.write("out/keep.txt", "an earlier file");
  const CliResult r = run_cli("rock.geo " + args + " -o out", dir.path());
  EXPECT_EQ(r.code, code) << r.output;
  for (const auto& p : parts)
    EXPECT_NE(r.output.find(p), std::string::npos) << "'" << p << "' missing from:\n" << r.output;
  size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "out")) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "keep.txt") << "left behind: " << e.path();
  }
  EXPECT_EQ(entries, 1u);
  return r;
}

}  // namespace

TEST(MeshCli, MissingFile) {
  TempDir dir("meshcli");
  const CliResult r = run_cli("nowhere.geo -dp 0.05", dir.path());
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("nowhere.geo: file not found"), std::string::npos) << r.output;
}

TEST(MeshCli, SyntaxErrorNamesTheFileAndLine) {
  expect_failure("SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 1, 1\nPhysical Surface(\"fluid\") = {1};\n",
                 "-dp 0.05", 3, {"rock.geo: gmsh cannot read it:", "line 3", "syntax error"});
}

TEST(MeshCli, UnmeshableGeometryGivesGmshsMessage) {
  // A curve loop that crosses itself: gmsh reads it but cannot mesh it.
  expect_failure(
      R"(Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 1, 0, 0.1}; Point(3) = {1, 0, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface("fluid") = {1};
)",
      "-dp 0.05", 3, {"rock.geo: gmsh cannot mesh it:", "recover"});
}

TEST(MeshCli, NoFluidGroupListsTheGroupsFound) {
  expect_failure("SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 1, 1};\nPhysical Surface(\"solid\") = {1};\n",
                 "-dp 0.05", 3,
                 {"rock.geo: no Physical Surface or Physical Volume named \"fluid\"", "\"solid\" (dim 2)"});
}

TEST(MeshCli, PeriodicLengthMustBeWholeDp) {
  // kGood is not periodic by itself: --periodic makes it so.
  expect_failure(kGood, "-dp 0.03 --periodic x,y", 3, {"rock.geo: the periodic length along x", "not a whole number"});
}

TEST(MeshCli, DpLargerThanTheFluid) {
  expect_failure(kGood, "-dp 5", 3, {"rock.geo: no lattice point falls inside the \"fluid\" region"});
}

TEST(MeshCli, Algorithm8IsReplacedInsteadOfCrashing) {
  TempDir dir("meshcli");
  dir.write("rock.geo", std::string("Mesh.Algorithm = 8;\n") + kGood);
  const CliResult r = run_cli("rock.geo -dp 0.05 -o out --quiet", dir.path());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Mesh.Algorithm = 8 crashes gmsh 4.8"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "fluid.vtu"));
}

TEST(MeshCli, UsageErrors) {
  TempDir dir("meshcli");
  EXPECT_EQ(run_cli("", dir.path()).code, 2);
  dir.write("rock.geo", kGood);
  EXPECT_EQ(run_cli("rock.geo", dir.path()).code, 2) << "no -dp";
  EXPECT_EQ(run_cli("rock.geo -dp 0.05 --periodic q", dir.path()).code, 2);
  EXPECT_EQ(run_cli("rock.geo -dp 0.05 -setnumber r abc", dir.path()).code, 2);
  EXPECT_EQ(run_cli("generate random --size 1 1", dir.path()).code, 2) << "required options missing";
  const CliResult help = run_cli("--help", dir.path());
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("generate"), std::string::npos);
}

TEST(MeshCli, GenerateThenMesh) {
  TempDir dir("meshcli");
  CliResult g = run_cli(
      "generate random --size 1e-3 1e-3 --porosity 0.6 --radius 8e-5 1.5e-4 --throat 4 --dp 2.5e-5 --seed 5 "
      "--periodic x,y -o rock.geo",
      dir.path());
  ASSERT_EQ(g.code, 0) << g.output;
  EXPECT_NE(g.output.find("target porosity 0.6"), std::string::npos) << g.output;
  const CliResult m = run_cli("rock.geo -dp 2.5e-5 -o particles", dir.path());
  ASSERT_EQ(m.code, 0) << m.output;
  for (const char* f :
       {"fluid.vtu", "wall_grains.vtu", "particles.vtu", "rock.msh", "case-snippet.toml", "summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "particles" / f)) << f;
  EXPECT_NE(m.output.find("porosity   sampled 0.6"), std::string::npos) << m.output;
  EXPECT_NE(m.output.find("gmshToFoam"), std::string::npos);
  EXPECT_EQ(run_cli("generate random --size 1e-3 1e-3 --porosity 0.05 --radius 1e-4 -o dense.geo", dir.path()).code, 3);
  EXPECT_EQ(run_cli("generate array --lattice square --solid-fraction 0.9 --cell 1 -o a.geo", dir.path()).code, 3);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a.geo"));
}
