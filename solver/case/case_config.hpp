#pragma once
// A case as read from case.toml: the physical set-up plus geometry, time control and output.
#include <filesystem>
#include <string>
#include <vector>

#include "physics/timestep.hpp"
#include "sph/physics_setup.hpp"

namespace porosph {

// Where a region's particles come from. Boxes and spheres take the points of the case lattice
// x = domain.min + (i + 1/2) dp that lie inside them; files bring their own positions.
struct Shape {
  enum class Type { box, sphere, file } type = Type::box;
  double min[3] = {0, 0, 0}, max[3] = {0, 0, 0};  // box
  double centre[3] = {0, 0, 0};
  double radius = 0;           // sphere (disc in 2D)
  std::filesystem::path file;  // particle file (.vtu or .csv)
};

struct FluidRegion {
  Shape shape;
  int phase = 0;
  double velocity[3] = {0, 0, 0};
  std::vector<double> concentration;  // initial value per species (file particles: unless the file has C.<name>)
  std::string where;                  // "file:line" of the entry, for messages
};

struct WallRegion {
  Shape shape;
  bool hollow = false;                // keep only the wall_layers next to the surface of a box or sphere
  int group = 0;                      // index into PhysicsSetup::groups
  int phase = 0;                      // the phase whose EOS turns the wall pressure into a density
  std::vector<double> concentration;  // held value per species (used where the group holds it fixed)
  std::string where;
};

// A line along which species concentrations (and density) are interpolated at every output time.
struct LineProbe {
  std::string name;  // file line_<name>.csv
  double from[3] = {0, 0, 0}, to[3] = {0, 0, 0};
  int points = 101;
};

struct TimeControl {
  double end = 0;
  double dt_fixed = 0;  // 0: adaptive
  TimestepLimits limits;
  double output_interval = 0;           // 0: only output_times (and the end)
  std::vector<double> output_times;     // extra output instants
  int history_every = 100;              // steps between history.csv lines
  double density_band[2] = {0.5, 2.0};  // rho / rho0 outside it stops the run (blow-up)
};

struct CaseConfig {
  std::filesystem::path file;  // case.toml
  std::filesystem::path dir;   // its directory: relative paths start here
  std::string name;
  PhysicsSetup physics;
  std::vector<FluidRegion> fluids;
  std::vector<WallRegion> walls;
  int wall_layers = 0;  // 0: enough for full kernel support, ceil(2h/dp)
  TimeControl time;
  std::string device = "cpu";  // cpu | cuda
  int threads = 0;
  std::filesystem::path output_dir = "out";
  std::vector<LineProbe> lines;
  double checkpoint_interval = 0;         // simulated seconds between checkpoints (0: none by time)
  double checkpoint_wall_interval = 600;  // wall seconds between checkpoints (0: none by wall time)
};

// Thrown for anything wrong in a case: the message names the file and, where known, the line and key.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// overrides: "section.key=value" (value in TOML syntax), applied over the file, e.g. "particles.dp=5e-5".
CaseConfig read_case(const std::filesystem::path& case_path, const std::vector<std::string>& overrides = {});

}  // namespace porosph
