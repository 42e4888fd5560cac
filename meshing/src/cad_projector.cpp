#include "cad_projector.hpp"

#include <gmsh.h>

#include <cmath>

#include "simplex_geometry.hpp"

namespace porosph::meshing {

CadProjector::CadProjector(const MeshedModel& m) : model_(m), failures_(m.entities.size(), 0) {}

bool CadProjector::project(int entity, const double x[3], double c[3], double n[3]) {
  // An entity that keeps failing (discrete geometry has no parametrisation) is not asked again; a
  // few failures are allowed for degenerate points such as the centre of a circle.
  if (failures_[entity] >= 8) return false;
  const int dim = model_.dim - 1;
  const int tag = model_.entities[entity].tag;
  std::vector<double> closest, param, deriv;
  try {
    gmsh::model::getClosestPoint(dim, tag, {x[0], x[1], model_.dim == 2 ? model_.plane_z : x[2]}, closest, param);
    if (closest.size() != 3) throw std::string("no projection");
    // gmsh 4.8 returns (0, 0) as the parametric coordinates of a point projected on an OpenCASCADE
    // surface: ask for them separately.
    gmsh::model::getParametrization(dim, tag, closest, param);
    if (param.size() != static_cast<size_t>(dim)) throw std::string("no parametrisation");
    if (dim == 1) {
      // In the plane the normal is the tangent turned by 90 degrees.
      gmsh::model::getDerivative(1, tag, param, deriv);
      if (deriv.size() != 3) throw std::string("no tangent");
      n[0] = -deriv[1];
      n[1] = deriv[0];
      n[2] = 0;
    } else {
      gmsh::model::getNormal(tag, param, deriv);
      if (deriv.size() != 3) throw std::string("no normal");
      for (int d = 0; d < 3; ++d) n[d] = deriv[d];
    }
  } catch (const std::string&) {
    ++failures_[entity];
    return false;
  }
  for (int d = 0; d < 3; ++d) c[d] = closest[d];
  if (model_.dim == 2) c[2] = 0;
  return geom::normalise(n) && std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
}

}  // namespace porosph::meshing
