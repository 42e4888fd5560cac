#pragma once
// Porous media made of grains (discs in 2D, spheres in 3D) in a box: the data behind the generators,
// independent of gmsh. geo_writer.hpp turns a Pack into an OpenCASCADE .geo.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace porosph::meshing::gen {

// Parameters that cannot give a medium (target porosity out of reach, grains that do not fit).
class GeneratorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Grain {
  double c[3] = {0, 0, 0};
  double r = 0;
};

struct Pack {
  int dim = 2;
  double min[3] = {0, 0, 0}, max[3] = {1, 1, 0};
  bool periodic[3] = {false, false, false};
  std::vector<Grain> grains;             // each grain once; across periodic sides it wraps
  std::vector<std::string> description;  // lines for the .geo header

  double box_measure() const;
  // Grain area or volume inside the box: periodic grains count whole, the rest clipped by the box.
  double solid_measure() const;
  double porosity() const { return 1 - solid_measure() / box_measure(); }
  // Porosity of the slab [lo, hi] along `axis` (grain parts in the slab, exact for discs and spheres;
  // for grains that cross a non-periodic side along another axis, the clipped part is not subtracted).
  double slab_porosity(int axis, double lo, double hi) const;
};

struct RandomPackOptions {
  int dim = 2;
  double size[3] = {1, 1, 1};  // box [0, size]
  bool periodic[3] = {false, false, false};
  double porosity = 0.5;        // target: fluid / box
  double r_min = 0, r_max = 0;  // radii drawn uniformly in [r_min, r_max]
  double min_gap = 0;           // smallest fluid gap between two grains, or a grain and a wall side
  uint64_t seed = 1;
  int attempts = 2000;  // random positions tried per grain before it is placed overlapping and pushed free
};

// Radii are drawn until their total reaches the target solid, scaled by a common factor (close to 1)
// so that the porosity is exact, and placed largest first (grain_placement.hpp) keeping min_gap from
// every grain and from non-periodic sides. A grain crossing a periodic side overlaps it by at least
// half the gap (no slivers of grain or fluid at the side).
Pack random_pack(const RandomPackOptions& o);

struct GradedPackOptions {
  RandomPackOptions base;                         // base.porosity is ignored
  int axis = 0;                                   // porosity varies along this axis (not periodic)
  double porosity_from = 0.3, porosity_to = 0.6;  // at the low and high end of the axis
  int bins = 10;                                  // slabs across the axis, each filled to its own target
};

// Porosity varying linearly along an axis: the box is cut into slabs, each filled (grain centres in the
// slab) to the porosity at its middle. The mean porosity is exact; the profile is smoothed by grains
// that straddle slabs.
Pack graded_pack(const GradedPackOptions& o);

}  // namespace porosph::meshing::gen
