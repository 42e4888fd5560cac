#pragma once
// Which OpenFOAM fields to write and where each comes from in the SPH output:
//   U            <- velocity                         [m/s]
//   p            <- pressure / rho_ref (kinematic, m^2/s^2, what incompressible solvers use)
//                   or pressure (dynamic, Pa) with --pressure dynamic; the header's dimensions say which
//   rho          <- density                          [kg/m^3]
//   alpha.<name> <- 1 where phase == k, else 0       (one per phase; "alpha" asks for all)
//   sphSupport   <- sum_j V_j W_j at the cell centre (diagnostic: ~1 inside the fluid)
//   sphCellCentres <- the cell centres interpolated to (diagnostic: compare with writeCellCentres' C)
//   <name>       <- a species: point array "C.<name>", "C_<name>" or "<name>" [kg/m^3]
//   NAME=ARRAY   <- any point array under a name of one's choice (dimensionless)
// The names C, Cx, Cy, Cz and V are refused: OpenFOAM's writeCellCentres and writeCellVolumes write
// the cell centres and volumes under them, into the same time directories.
#include <string>
#include <vector>

#include "io/vtu.hpp"

namespace porosph::foam {

struct FieldRecipe {
  enum class Source { velocity, pressure, density, phase_fraction, support, centres, array };
  std::string name;
  Source source = Source::array;
  int phase = -1;     // phase_fraction
  std::string array;  // array
  int components = 1;
  std::string dimensions, note;
};

bool is_reserved_name(const std::string& name);

// Arrays every PoroSPH output has; anything else in a file is taken for a species concentration.
bool is_solver_array(const std::string& name);

// requested empty: U, p, rho, every alpha and every species array. Throws InputError for unknown or
// duplicate names and for C; warnings gets what the defaults skipped.
std::vector<FieldRecipe> resolve_fields(const std::vector<std::string>& requested, const VtuData& data,
                                        const std::vector<std::string>& phase_names, bool kinematic_pressure,
                                        std::vector<std::string>& warnings);

}  // namespace porosph::foam
