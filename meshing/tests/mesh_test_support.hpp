#pragma once
// Helpers for the meshing tests: mesh a .geo text in-process, read back the particles it wrote, test
// lattice occupancy, and run the porosph-mesh executable.
#include <array>
#include <string>
#include <vector>

#include "generators/grain_pack.hpp"
#include "mesh_command.hpp"
#include "support/test_support.hpp"

namespace porosph::meshing::test {

// Meshes `geo` (written as dir/name) into dir/out.
MeshReport mesh_geo_text(const porosph::test::TempDir& dir, const std::string& geo, double dp,
                         const std::string& name = "rock.geo", MeshRunOptions o = {});

// particles.vtu as written by porosph-mesh.
struct Particles {
  std::vector<std::array<double, 3>> x, normal;
  std::vector<int> kind, group;
  std::vector<double> distance;
  size_t size() const { return x.size(); }
};
Particles read_particles(const std::filesystem::path& out_dir);

// Occupancy of the sample's lattice by the particles (0 empty, 1 fluid, 2 wall); each particle must sit
// on a lattice point of the domain (a test failure otherwise).
std::vector<uint8_t> occupancy(const ParticleSample& s, const Particles& p);

// Grain centres and radii including the periodic images that reach into the box.
std::vector<gen::Grain> with_images(const gen::Pack& p);

struct CliResult {
  int code = -1;
  std::string output;  // stdout and stderr
};
// Runs porosph-mesh with the arguments (a shell command line fragment) in `cwd`.
CliResult run_cli(const std::string& args, const std::filesystem::path& cwd);

}  // namespace porosph::meshing::test
