#pragma once
// SurfaceProjector on the CAD entities of the model gmsh holds (OpenCASCADE or built-in kernel).
#include <vector>

#include "meshed_model.hpp"
#include "surface_projector.hpp"

namespace porosph::meshing {

class CadProjector final : public SurfaceProjector {
 public:
  explicit CadProjector(const MeshedModel& m);
  bool project(int entity, const double x[3], double c[3], double n[3]) override;

 private:
  const MeshedModel& model_;
  std::vector<int> failures_;  // failed projections per entity
};

}  // namespace porosph::meshing
