#pragma once
// Text of OpenFOAM ASCII field files: volScalarField / volVectorField with a boundaryField entry for
// every patch of the mesh, and a time directory's uniform/time dictionary.
#include <string>
#include <vector>

#include "poly_mesh.hpp"

namespace porosph::foam {

struct CellField {
  std::string name;
  int components = 1;          // 1: volScalarField, 3: volVectorField
  std::string dimensions;      // e.g. "[0 1 -1 0 0 0 0]"
  std::string note;            // a comment line saying what the field is
  std::vector<double> values;  // components per cell
};

// Boundary conditions: constraint patches (empty, cyclic, symmetry, symmetryPlane, wedge) take their
// own type; on walls a vector field is noSlip (the rock is at rest) and scalars are zeroGradient;
// every other patch is zeroGradient. That keeps the fields readable by every tool and usable as
// initial conditions of simpleFoam & co.
std::string vol_field_text(const CellField& field, const PolyMesh& mesh, const std::string& time_name);

std::string uniform_time_text(double time, const std::string& time_name, long index);

// Shortest text that reads back to the same double.
std::string format_number(double v);

// OpenFOAM's name for a time value (general format, 6 significant digits, as timePrecision 6).
std::string time_name(double t);

// Patch types whose field entry is the type alone.
bool is_constraint_patch(const std::string& type);

}  // namespace porosph::foam
