#pragma once
// sphToFoam as a library call: one SPH output time -> one OpenFOAM time directory on a polyMesh.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace porosph::foam {

// Options that cannot work together with the inputs (unknown field, no smoothing length, ...).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConvertOptions {
  std::filesystem::path sph;                      // particles_NNNN.vtu, series.pvd, or an output directory
  std::filesystem::path foam_case;                // holds constant/polyMesh
  std::optional<double> time;                     // SPH output time (default: the latest)
  std::string output;                             // time directory name (default: the time, as OpenFOAM names it)
  std::vector<std::string> fields;                // default: U p rho alpha and the species in the file
  std::optional<std::filesystem::path> sph_case;  // case.toml or its directory: dim, dp, h, periodicity, phases
  std::vector<std::string> sph_set;               // the --set overrides that SPH run used
  double h = 0, dp = 0, h_over_dp = 0;            // 0: from the case, else dp from particle volumes and h = 2 dp
  int dimension = 0;                              // 0: from the case, else 2 when all particles share one z
  std::vector<std::string> phase_names;           // default: the case's, else phase0, phase1, ...
  std::string pressure = "kinematic";             // units of p: kinematic (p/rho_ref) or dynamic (Pa)
  double rho_ref = 0;                             // 0: the case's first rho0, else the mean fluid density
  double min_support = 0.1;
  std::string fallback = "nearest";  // nearest | zero
  bool include_walls = true;         // U, p, rho from wall particles too (alpha and species never)
  bool overwrite = false;
};

struct ConvertReport {
  std::filesystem::path directory, sph_file;
  double time = 0;
  int dim = 0;
  double h = 0, dp = 0, rho_ref = 0;
  size_t cells = 0, particles = 0, wall_particles = 0;  // fluid particles; walls used for U, p, rho
  size_t fallback_cells = 0, fallback_cells_flow = 0;   // fluid-only fields; U, p, rho
  double min_support = 0, mean_support = 0;
  bool periodic[3] = {false, false, false};
  std::vector<std::string> fields, warnings;
  std::string pressure;
};

ConvertReport sph_to_foam(const ConvertOptions& options);

}  // namespace porosph::foam
