#pragma once
// Face centres and area vectors, cell centres and volumes of a polyMesh, computed the way OpenFOAM's
// primitiveMesh does, so that the cell centres sphToFoam interpolates to are the ones OpenFOAM uses
// (postProcess -func writeCellCentres):
//  - a face is split into triangles about the average of its points; its area vector is the sum of
//    the triangles' and its centre their area-weighted centroid (triangles are taken directly);
//  - a cell is split into pyramids from each face to the average of its face centres; its volume is
//    the sum of the pyramids' and its centre their volume-weighted centroid.
#include <vector>

#include "poly_mesh.hpp"

namespace porosph::foam {

struct MeshGeometry {
  std::vector<Vec3> face_centres, face_areas;  // area vectors point out of the owner cell
  std::vector<Vec3> cell_centres;
  std::vector<double> cell_volumes;
};

// IoError (naming the polyMesh) for cells of zero or negative volume: an inside-out mesh.
MeshGeometry compute_geometry(const PolyMesh& mesh);

}  // namespace porosph::foam
