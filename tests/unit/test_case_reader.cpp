// case.toml: a valid case reads; every kind of bad input is refused with a message naming the file,
// the key and (where the value exists) its line, before any particle is made.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "case/case_config.hpp"
#include "case/particle_builder.hpp"
#include "sph/make_params.hpp"
#include "support/case_text.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

const char* kValid = R"([case]
dimension = 2

[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
periodic = ["x"]

[particles]
dp = 0.05

[[phases]]
name = "water"
rho0 = 1000
c0 = 10.0
nu = 1e-6

[[fluid]]
box = { min = [0.0, 0.0], max = [1.0, 0.5] }

[time]
end = 0.1
)";

}  // namespace

TEST(CaseReader, ValidCaseReads) {
  TempDir dir("case");
  dir.write("case.toml", kValid);
  const CaseConfig c = read_case(dir.path());
  EXPECT_EQ(c.physics.dim, 2);
  EXPECT_DOUBLE_EQ(c.physics.dp, 0.05);
  EXPECT_DOUBLE_EQ(c.physics.h, 0.1);  // default h = 2 dp
  EXPECT_TRUE(c.physics.periodic[0]);
  EXPECT_FALSE(c.physics.periodic[1]);
  ASSERT_EQ(c.physics.phases.size(), 1u);
  EXPECT_DOUBLE_EQ(c.physics.phases[0].rho0, 1000.0);  // integer accepted as a number
  const ParticleSet ps = build_particles(c);
  EXPECT_EQ(ps.count(Kind::fluid), 20u * 10u);
}

TEST(CaseReader, UnknownKeyIsAnErrorWithItsLine) {
  expect_error(replace(kValid, "dp = 0.05", "dp = 0.05\nsmoothing = 1.3"),
               {"unknown key 'particles.smoothing'", "11 |"});
  expect_error(std::string(kValid) + "\n[solver]\nx = 1\n", {"unknown key 'solver'"});
}

TEST(CaseReader, WrongTypeNamesTheKey) {
  expect_error(replace(kValid, "dp = 0.05", "dp = \"fine\""), {"particles.dp", "expected a number", "10 |"});
  expect_error(replace(kValid, "dimension = 2", "dimension = 2.5"), {"case.dimension", "integer"});
  expect_error(replace(kValid, "periodic = [\"x\"]", "periodic = \"x\""), {"domain.periodic"});
}

TEST(CaseReader, ImpossibleValuesAreRefused) {
  expect_error(replace(kValid, "dp = 0.05", "dp = -0.05"), {"particles.dp", "must be > 0"});
  expect_error(replace(kValid, "dp = 0.05", "dp = 0"), {"particles.dp", "must be > 0"});
  expect_error(replace(kValid, "end = 0.1", "end = -1"), {"time.end", "must be >= 0"});
  expect_error(replace(kValid, "rho0 = 1000", "rho0 = nan"), {"phases[0].rho0", "finite"});
  expect_error(replace(kValid, "c0 = 10.0", "c0 = inf"), {"phases[0].c0", "finite"});
  expect_error(replace(kValid, "nu = 1e-6", "nu = -1e-6"), {"phases[0].nu", ">= 0"});
  expect_error(replace(kValid, "max = [1.0, 1.0]", "max = [1.0, -1.0]"), {"domain.max", "exceed min"});
  expect_error(replace(kValid, "periodic = [\"x\"]", "periodic = [\"z\"]"), {"domain.periodic", "not an axis"});
  // the periodic length must close the lattice
  expect_error(replace(kValid, "max = [1.0, 1.0]", "max = [1.01, 1.0]"), {"whole number of dp"});
  expect_error(std::string(kValid) + "\n[neighbours]\nskin = -0.1\n", {"neighbours.skin", "must be in [0, 1]"});
  expect_error(std::string(kValid) + "\n[neighbours]\nskin = 1.5\n", {"neighbours.skin", "must be in [0, 1]"});
  expect_error(std::string(kValid) + "\n[neighbours]\nsking = 0.1\n", {"unknown key 'neighbours.sking'"});
}

TEST(CaseReader, NeighbourSkinReads) {
  TempDir dir("case");
  dir.write("case.toml", std::string(kValid) + "\n[neighbours]\nskin = 0.1\n");
  EXPECT_DOUBLE_EQ(read_case(dir.path()).physics.skin, 0.1);
  dir.write("case.toml", kValid);
  EXPECT_EQ(read_case(dir.path()).physics.skin, 0.0);  // sorted every step unless asked
}

TEST(CaseReader, MissingPiecesAreNamed) {
  expect_error(replace(kValid, "[time]\nend = 0.1\n", ""), {"missing required key 'time'"});
  expect_error(replace(kValid, "[[phases]]\nname = \"water\"\nrho0 = 1000\nc0 = 10.0\nnu = 1e-6\n", ""), {"phases"});
  expect_error(replace(kValid, "box = {", "phase = \"oil\"\nbox = {"), {"no phase named 'oil'"});
  expect_error(replace(kValid, "box = { min = [0.0, 0.0], max = [1.0, 0.5] }", "file = \"missing.vtu\""),
               {"missing.vtu", "does not exist"});
}

TEST(CaseReader, SyntaxErrorNamesFileAndLine) {
  expect_error(replace(kValid, "dp = 0.05", "dp = = 0.05"), {"not valid TOML", "10"});
}

TEST(CaseReader, MissingFileIsReported) {
  TempDir dir("case");
  try {
    read_case(dir.path());
    FAIL() << "no error for a directory without case.toml";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml: case file not found"), std::string::npos) << e.what();
  }
}

TEST(CaseReader, OverridesReplaceValues) {
  TempDir dir("case");
  dir.write("case.toml", kValid);
  const CaseConfig c = read_case(dir.path(), {"particles.dp=0.025", "time.end=2", "physics.gravity=[0.0, -9.81]"});
  EXPECT_DOUBLE_EQ(c.physics.dp, 0.025);
  EXPECT_DOUBLE_EQ(c.time.end, 2.0);
  EXPECT_DOUBLE_EQ(c.physics.gravity[1], -9.81);
  EXPECT_THROW(read_case(dir.path(), {"particles.dp"}), CaseError);
  EXPECT_THROW(read_case(dir.path(), {"particles.dp=[[["}), CaseError);
}

// Fourtakas' term reads from its name; its hydrostatic gradient rho0 g / c0^2 has no part along a periodic
// direction, whose density has no hydrostatic profile.
TEST(CaseReader, DensityDiffusionForms) {
  TempDir dir("case");
  dir.write("case.toml",
            std::string(kValid) + "[physics]\ngravity = [-1.0, -9.81]\ndensity_diffusion = \"fourtakas\"\n");
  const CaseConfig c = read_case(dir.path());
  EXPECT_EQ(c.physics.density_diffusion, DensityDiffusion::fourtakas);
  const auto s = make_sph_params<2, double>(c.physics);
  EXPECT_EQ(s.hydrostatic_gradient[0][0], 0.0);  // x is periodic
  EXPECT_DOUBLE_EQ(s.hydrostatic_gradient[0][1], 1000 * -9.81 / (10.0 * 10.0));
  expect_error(std::string(kValid) + "[physics]\ndensity_diffusion = \"delta\"\n",
               {"physics.density_diffusion", "\"none\", \"molteni\" or \"fourtakas\""});
}

TEST(CaseReader, FluidRegionsAndWallsFollowTheLatticeRules) {
  const std::string text = replace(
      replace(kValid, "box = { min = [0.0, 0.0], max = [1.0, 0.5] }",
              "box = { min = [0.0, 0.0], max = [1.0, 1.0] }\n\n[[fluid]]\nsphere = { centre = [0.5, 0.5], radius = "
              "0.2 }\nvelocity = [1.0, 0.0]\n\n[[wall]]\nplate = { axis = \"y\", at = 0.2, side = \"below\" }"),
      "min = [0.0, 0.0]\nmax = [1.0, 1.0]", "min = [0.0, 0.0]\nmax = [1.0, 1.0]");
  TempDir dir("case");
  dir.write("case.toml", text);
  const ParticleSet ps = build_particles(read_case(dir.path()));
  size_t moving = 0, wall = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (Tag::is_wall(ps.tag[i])) {
      ++wall;
      EXPECT_LT(ps.pos[1][i], 0.2);
      EXPECT_GT(ps.pos[1][i], 0.2 - 4 * 0.05);  // ceil(2h/dp) = 4 layers
    } else if (ps.vel[0][i] == 1.0) {
      ++moving;
      EXPECT_LE(std::hypot(ps.pos[0][i] - 0.5, ps.pos[1][i] - 0.5), 0.2 + 1e-12);
    }
  }
  EXPECT_EQ(wall, 20u * 4u);
  EXPECT_GT(moving, 40u);
  EXPECT_EQ(ps.size(), 20u * 20u);  // walls replaced fluid; nothing doubled
}

// Every case committed under bench/ and tutorials/ reads with this reader, so that a change to the case
// file's keys or checks cannot leave a benchmark or a tutorial behind unnoticed. The particles are not
// built (some cases hold millions); a case whose particle files its Allrun meshes first (into its
// particles/ folder) may stop at them, and at nothing else.
TEST(CaseReader, EveryCommittedCaseReads) {
  int cases = 0, meshed = 0;
  for (const char* top : {"bench", "tutorials"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(source_root() / top)) {
      if (e.path().filename() != "case.toml") continue;
      ++cases;
      try {
        read_case(e.path());
      } catch (const CaseError& err) {
        const std::string unmeshed = "particle file '" + (e.path().parent_path() / "particles").string() + "/";
        const std::string what = err.what();
        if (what.find(unmeshed) != std::string::npos && what.find("does not exist") != std::string::npos)
          ++meshed;
        else
          ADD_FAILURE() << what;
      }
    }
  std::printf("    %d committed cases read, %d of them up to the particle files their Allrun meshes\n", cases, meshed);
  EXPECT_GE(cases, 20);
  EXPECT_LE(meshed, 1);
}
