#pragma once
#include <stdexcept>

namespace porosph::meshing {

// The input cannot be turned into particles (a .geo gmsh cannot read or mesh, no fluid group, options
// that do not fit the geometry); the message names the file and, where there is one, gmsh's message.
class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace porosph::meshing
