// The transport parts of case.toml ([[species]], [[reactions]], concentration tables, [[output.line]]):
// valid input reads into the set-up and the particles; every kind of bad input is refused naming the key.
#include <gtest/gtest.h>

#include <cmath>

#include "case/particle_builder.hpp"
#include "support/case_text.hpp"

using namespace porosph;
using namespace porosph::test;

namespace {

const char* kSpecies = R"([case]
dimension = 2

[domain]
min = [0.0, -0.2]
max = [1.0, 1.0]

[particles]
dp = 0.05

[[phases]]
name = "water"
rho0 = 1000
c0 = 10.0
nu = 1e-6

[[phases]]
name = "oil"
rho0 = 900
c0 = 10.0
nu = 1e-6

[[species]]
name = "A"
D = { water = 0.01, oil = 0.002 }
half_life = 2.0

[[species]]
name = "B"
parent = "A"
lambda = 0.1
D = 0.001

[[species]]
name = "light"
density = 800.0
reference_concentration = 2.0

[[reactions]]
reactants = ["A", "B"]
products = ["light"]
rate = 3.0

[[fluid]]
phase = "water"
box = { min = [0.0, 0.0], max = [1.0, 0.5] }
concentration = { A = 1.5, light = 1.0 }

[[fluid]]
phase = "oil"
box = { min = [0.0, 0.5], max = [1.0, 1.0] }

[[wall]]
name = "floor"
phase = "water"
plate = { axis = "y", at = 0.0, side = "below" }
concentration = { B = 0.5 }

[time]
end = 0.1
diffusion_factor = 0.05

[output]
directory = "results"
checkpoint_interval = 0.05

[[output.line]]
name = "axis"
from = [0.5, 0.0]
to = [0.5, 1.0]
points = 11
)";

}  // namespace

TEST(SpeciesReader, SpeciesReactionsAndProbesRead) {
  TempDir dir("case");
  dir.write("case.toml", kSpecies);
  const CaseConfig c = read_case(dir.path());
  const TransportSetup& t = c.physics.transport;
  ASSERT_EQ(t.species.size(), 3u);
  EXPECT_EQ(t.species[0].D, (std::vector<double>{0.01, 0.002}));   // per phase
  EXPECT_EQ(t.species[1].D, (std::vector<double>{0.001, 0.001}));  // one number: every phase
  EXPECT_EQ(t.species[2].D, (std::vector<double>{0.0, 0.0}));      // absent: 0
  EXPECT_DOUBLE_EQ(t.species[0].lambda, std::log(2.0) / 2.0);
  EXPECT_EQ(t.species[1].parent, 0);
  EXPECT_EQ(t.daughter(0), 1);
  EXPECT_DOUBLE_EQ(t.species[2].density, 800.0);
  EXPECT_TRUE(t.miscible());
  EXPECT_EQ(t.average, PairAverage::harmonic);
  ASSERT_EQ(t.reactions.size(), 1u);
  EXPECT_EQ(t.reactions[0].reactants, (std::vector<int>{0, 1}));
  EXPECT_EQ(t.reactions[0].products, (std::vector<int>{2}));
  // the case's reaction, then A -> B and B -> nothing from the decays
  const auto all = t.all_reactions();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[1].products, (std::vector<int>{1}));
  EXPECT_TRUE(all[2].products.empty());
  EXPECT_DOUBLE_EQ(c.time.limits.diffusion, 0.05);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0].points, 11);
  EXPECT_DOUBLE_EQ(c.lines[0].to[1], 1.0);
  EXPECT_DOUBLE_EQ(c.checkpoint_interval, 0.05);          // [output] holds both the checkpoint keys and the probes
  EXPECT_EQ(c.physics.groups[0].fixed_species, 1u << 1);  // the wall holds B

  // particles: concentrations per region, the miscible mass follows (phi = 1/2: rho0 = 900)
  const ParticleSet ps = build_particles(c);
  ASSERT_EQ(ps.conc.size(), 3u);
  size_t water = 0, oil = 0, wall = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (Tag::is_wall(ps.tag[i])) {
      ++wall;
      EXPECT_EQ(ps.conc[1][i], 0.5);
    } else if (Tag::phase(ps.tag[i]) == 0) {
      ++water;
      EXPECT_EQ(ps.conc[0][i], 1.5);
      EXPECT_EQ(ps.conc[2][i], 1.0);
      EXPECT_NEAR(ps.rho[i], 1000 + (800 - 1000) * 0.5, 1e-12);
      EXPECT_NEAR(ps.mass[i], ps.rho[i] * 0.05 * 0.05, 1e-15);
    } else {
      ++oil;
      EXPECT_EQ(ps.conc[0][i], 0.0);
      EXPECT_EQ(ps.rho[i], 900.0);
    }
  }
  EXPECT_GT(water, 0u);
  EXPECT_GT(oil, 0u);
  EXPECT_GT(wall, 0u);
}

TEST(SpeciesReader, ReactionsAndConcentrationsNeedSpecies) {
  // kSpecies without its [[species]] entries (and so without the tables that name them)
  std::string text = kSpecies;
  text.erase(text.find("[[species]]"), text.find("[[reactions]]") - text.find("[[species]]"));
  expect_error(text, {"reactions need [[species]]"});
  text.erase(text.find("[[reactions]]"), text.find("[[fluid]]") - text.find("[[reactions]]"));
  expect_error(text, {"fluid[0].concentration", "no [[species]]"});
}

TEST(SpeciesReader, BadSpeciesAreRefused) {
  expect_error(replace(kSpecies, "name = \"B\"", "name = \"A\""), {"species[1].name", "defined twice"});
  expect_error(replace(kSpecies, "name = \"B\"", "name = \"2B\""), {"species[1].name", "letters"});
  expect_error(replace(kSpecies, "D = 0.001", "D = -0.001"), {"species[1].D", ">= 0"});
  expect_error(replace(kSpecies, "oil = 0.002", "gas = 0.002"), {"no phase named 'gas'"});
  expect_error(replace(kSpecies, "half_life = 2.0", "half_life = 2.0\nlambda = 0.3"), {"lambda or half_life"});
  expect_error(replace(kSpecies, "half_life = 2.0", "half_life = 0"), {"species[0].half_life", "> 0"});
  expect_error(replace(kSpecies, "parent = \"A\"", "parent = \"X\""), {"species[1].parent", "no species named 'X'"});
  expect_error(replace(kSpecies, "parent = \"A\"", "parent = \"B\""), {"species[1].parent", "own parent"});
  expect_error(replace(kSpecies, "half_life = 2.0", ""), {"species[1].parent", "does not decay"});
  // a loop A -> B -> A and a branch A -> B, A -> light
  expect_error(replace(kSpecies, "half_life = 2.0", "half_life = 2.0\nparent = \"B\""), {"parent", "loop"});
  expect_error(replace(kSpecies, "density = 800.0", "density = 800.0\nparent = \"A\""), {"already the parent"});
  expect_error(replace(kSpecies, "reference_concentration = 2.0", "reference_concentration = -1"),
               {"species[2].reference_concentration", "> 0"});
  expect_error(replace(kSpecies, "lambda = 0.1", "lambda = 0.1\nreference_concentration = 1.0"),
               {"species[1].reference_concentration", "density"});
  expect_error(replace(kSpecies, "lambda = 0.1", "lambda = 0.1\ncolour = \"red\""),
               {"unknown key 'species[1].colour'"});
}

TEST(SpeciesReader, BadReactionsAreRefused) {
  expect_error(replace(kSpecies, "reactants = [\"A\", \"B\"]", "reactants = [\"A\", \"Z\"]"),
               {"reactions[0].reactants", "no species named 'Z'"});
  expect_error(replace(kSpecies, "reactants = [\"A\", \"B\"]", "reactants = [\"A\", \"A\"]"), {"must differ"});
  expect_error(replace(kSpecies, "reactants = [\"A\", \"B\"]", "reactants = [\"A\", \"B\", \"light\"]"),
               {"one (first order) or two"});
  expect_error(replace(kSpecies, "products = [\"light\"]", "products = [\"light\", \"light\"]"), {"listed twice"});
  expect_error(replace(kSpecies, "rate = 3.0", "rate = -3.0"), {"reactions[0].rate", ">= 0"});
  expect_error(replace(kSpecies, "rate = 3.0", ""), {"missing required key 'reactions[0].rate'"});
}

TEST(SpeciesReader, BadConcentrationsAreRefused) {
  expect_error(replace(kSpecies, "A = 1.5, light = 1.0", "A = 1.5, C = 1.0"), {"no species named 'C'"});
  expect_error(replace(kSpecies, "A = 1.5, light = 1.0", "A = -1.5"), {"fluid[0].concentration.A", ">= 0"});
  // a miscible species is a volume fraction: C / reference_concentration <= 1
  expect_error(replace(kSpecies, "A = 1.5, light = 1.0", "light = 2.5"), {"concentration.light", "at most"});
  expect_error(replace(kSpecies, "concentration = { B = 0.5 }", "concentration = 0.5"), {"expected a table"});
}

TEST(SpeciesReader, WallGroupsHoldOneConcentration) {
  const std::string two = replace(kSpecies, "[time]",
                                  "[[wall]]\nname = \"roof\"\ngroup = \"floor\"\nphase = \"water\"\n"
                                  "plate = { axis = \"y\", at = 1.0, side = \"above\" }\n\n[time]");
  expect_error(two, {"wall group 'floor'", "same concentration"});
}

TEST(SpeciesReader, BadLinesAndFactorsAreRefused) {
  expect_error(replace(kSpecies, "points = 11", "points = 1"), {"output.line[0].points", ">= 2"});
  expect_error(replace(kSpecies, "to = [0.5, 1.0]", "to = [0.5, 0.0]"), {"output.line[0].to", "differ"});
  expect_error(replace(kSpecies, "from = [0.5, 0.0]", "from = [0.5]"), {"output.line[0].from", "expected 2"});
  expect_error(replace(kSpecies, "name = \"axis\"", "name = \"a/b\""), {"output.line[0].name"});
  expect_error(replace(kSpecies, "diffusion_factor = 0.05", "diffusion_factor = 2"), {"time.diffusion_factor"});
  expect_error(replace(kSpecies, "diffusion_factor = 0.05", "reaction_factor = 0"), {"time.reaction_factor"});
  expect_error(replace(kSpecies, "[[species]]\nname = \"A\"",
                       "[physics]\ndiffusion_average = \"mean\"\n\n[[species]]\nname = \"A\""),
               {"physics.diffusion_average"});
}
