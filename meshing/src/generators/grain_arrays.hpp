#pragma once
// Regular arrays of grains at a given solid fraction: square and hexagonal arrays of discs, simple
// cubic, body-centred and face-centred cubic arrays of spheres. Their periodic unit cells have
// analytic permeabilities (Sangani & Acrivos 1982), which makes them the checks of choice.
#include <string>

#include "generators/grain_pack.hpp"

namespace porosph::meshing::gen {

enum class ArrayLattice { square, hexagonal, sc, bcc, fcc };

struct ArrayOptions {
  ArrayLattice lattice = ArrayLattice::square;
  double solid_fraction = 0.2;  // grain area (volume) / cell area (volume)
  double cell = 1;              // side l of the cubic cell; the hexagonal cell is l x sqrt(3) l
  int cells[3] = {1, 1, 1};     // cells along x, y, z (a channel: N along x)
  bool periodic[3] = {true, true, true};
  // > 0: the particle spacing the array is meant for. A periodic lattice must close on itself, so the
  // box must be a whole number of dp long: the hexagonal cell's height sqrt(3) l is rounded to whole dp
  // (stretching the array by at most dp / (2 sqrt(3) l)); other cells must already fit.
  double dp = 0;
};

int array_dimension(ArrayLattice l);
ArrayLattice parse_array_lattice(const std::string& name);  // GeneratorError for unknown names
// The solid fraction at which grains touch.
double touching_fraction(ArrayLattice l);

Pack regular_array(const ArrayOptions& o);

}  // namespace porosph::meshing::gen
