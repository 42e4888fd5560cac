#pragma once
// Exact geometry behind the boundary mesh: the mesh is a polygon/polyhedron a little inside curved
// walls, the CAD model is the real surface. The sampler asks this interface for the true closest point
// and normal; where it cannot answer (discrete geometry, a failed projection) the mesh value stands.
namespace porosph::meshing {

class SurfaceProjector {
 public:
  virtual ~SurfaceProjector() = default;
  // Closest point c on boundary entity `entity` (index into MeshedModel::entities) to x, and a unit
  // normal n of the surface there (either orientation). False where the geometry cannot tell.
  virtual bool project(int entity, const double x[3], double c[3], double n[3]) = 0;
};

}  // namespace porosph::meshing
