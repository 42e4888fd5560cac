#pragma once
// `porosph-mesh GEO -dp DP ...`: .geo -> particle files, case snippet, summary and OpenFOAM mesh.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "foam_msh.hpp"
#include "geo_loader.hpp"
#include "particle_sampler.hpp"

namespace porosph::meshing {

struct MeshRunOptions {
  LoadOptions load;      // geo, dp, mesh size, forced periodic axes
  SampleOptions sample;  // dp, h/dp, layers
  std::filesystem::path out_dir = ".";
  std::vector<std::pair<std::string, double>> set_numbers;  // -setnumber NAME VALUE
  bool foam = true;                                         // also write <stem>.msh for gmshToFoam
  double foam_thickness = 0;                                // 2D extrusion (0: the mesh size)
  bool verbose = false;                                     // gmsh prints its messages
};

struct MeshReport {
  std::string geo;
  std::string kernel;
  int dim = 0;
  size_t cells = 0, facets = 0;  // mesh of the fluid region
  double mesh_size = 0;
  double model_min[3] = {0, 0, 0}, model_max[3] = {0, 0, 0};
  std::string fluid_measure_source;
  ParticleSample sample;
  std::vector<std::string> warnings;
  std::vector<std::string> files;  // written into out_dir
  std::string foam_file;           // "" when not written
  FoamMeshInfo foam;
  double seconds_mesh = 0, seconds_sample = 0, seconds_write = 0;
};

// Throws MeshError (bad input) or IoError (cannot write); on either nothing is left in out_dir.
MeshReport run_mesh(const MeshRunOptions& o);

}  // namespace porosph::meshing
