#include "support/block_poly_mesh.hpp"

#include <fstream>
#include <sstream>
#include <vector>

namespace porosph::test {

namespace {
void write_file(const std::filesystem::path& p, const std::string& cls, const std::string& body) {
  std::ofstream out(p);
  out.precision(17);
  out << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " << cls << ";\n    object "
      << p.filename().string() << ";\n}\n// written by the PoroSPH test suite\n"
      << body;
}
}  // namespace

std::filesystem::path write_block_poly_mesh(const std::filesystem::path& case_dir, const BlockMeshSpec& s) {
  const auto dir = case_dir / "constant" / "polyMesh";
  std::filesystem::create_directories(dir);
  const int nx = s.cells[0], ny = s.cells[1], nz = s.cells[2];
  auto pid = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  auto cid = [&](int i, int j, int k) { return (k * ny + j) * nx + i; };

  std::ostringstream pts;
  pts.precision(17);
  pts << (nx + 1) * (ny + 1) * (nz + 1) << "\n(\n";
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        std::array<double, 3> p{s.lo[0] + (s.hi[0] - s.lo[0]) * i / nx, s.lo[1] + (s.hi[1] - s.lo[1]) * j / ny,
                                s.lo[2] + (s.hi[2] - s.lo[2]) * k / nz};
        if (s.map) p = s.map(p);
        pts << '(' << p[0] << ' ' << p[1] << ' ' << p[2] << ")\n";
      }
  pts << ")\n";

  // Faces normal to axis a through point corner (i, j, k), vertex order giving the +a normal.
  auto face = [&](int a, int i, int j, int k) -> std::array<int, 4> {
    if (a == 0) return {pid(i, j, k), pid(i, j + 1, k), pid(i, j + 1, k + 1), pid(i, j, k + 1)};
    if (a == 1) return {pid(i, j, k), pid(i, j, k + 1), pid(i + 1, j, k + 1), pid(i + 1, j, k)};
    return {pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k), pid(i, j + 1, k)};
  };
  std::vector<std::array<int, 4>> faces;
  std::vector<int> owner, neighbour;
  auto internal = [&](const std::array<int, 4>& f, int own, int nei) {
    faces.push_back(f);
    owner.push_back(own);
    neighbour.push_back(nei);
  };
  // Internal faces, ordered by owner then neighbour (OpenFOAM's upper-triangular order).
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) internal(face(0, i + 1, j, k), cid(i, j, k), cid(i + 1, j, k));
        if (j + 1 < ny) internal(face(1, i, j + 1, k), cid(i, j, k), cid(i, j + 1, k));
        if (k + 1 < nz) internal(face(2, i, j, k + 1), cid(i, j, k), cid(i, j, k + 1));
      }
  std::vector<size_t> patch_start, patch_size;
  auto reversed = [](std::array<int, 4> f) { return std::array<int, 4>{f[0], f[3], f[2], f[1]}; };
  for (int side = 0; side < 6; ++side) {
    const int a = side / 2;
    const bool high = side % 2 == 1;
    patch_start.push_back(faces.size());
    const int n1 = a == 0 ? ny : nx, n2 = a == 2 ? ny : nz;
    for (int v = 0; v < n2; ++v)
      for (int u = 0; u < n1; ++u) {
        int i = 0, j = 0, k = 0, ci = 0, cj = 0, ck = 0;
        if (a == 0) j = cj = u, k = ck = v, i = high ? nx : 0, ci = high ? nx - 1 : 0;
        if (a == 1) i = ci = u, k = ck = v, j = high ? ny : 0, cj = high ? ny - 1 : 0;
        if (a == 2) i = ci = u, j = cj = v, k = high ? nz : 0, ck = high ? nz - 1 : 0;
        const auto f = face(a, i, j, k);
        faces.push_back(high ? f : reversed(f));
        owner.push_back(cid(ci, cj, ck));
      }
    patch_size.push_back(faces.size() - patch_start.back());
  }

  std::ostringstream fs, os, ns, bs;
  fs << faces.size() << "\n(\n";
  for (const auto& f : faces) fs << "4(" << f[0] << ' ' << f[1] << ' ' << f[2] << ' ' << f[3] << ")\n";
  fs << ")\n";
  os << owner.size() << "\n(\n";
  for (const int o : owner) os << o << "\n";
  os << ")\n";
  ns << neighbour.size() << "\n(\n";
  for (const int n : neighbour) ns << n << "\n";
  ns << ")\n";
  static const char* names[6] = {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  bs << "6\n(\n";
  for (int p = 0; p < 6; ++p)
    bs << "    " << names[p] << "\n    {\n        type " << s.patch_types[p] << ";\n        nFaces " << patch_size[p]
       << ";\n        startFace " << patch_start[p] << ";\n    }\n";
  bs << ")\n";
  write_file(dir / "points", "vectorField", pts.str());
  write_file(dir / "faces", "faceList", fs.str());
  write_file(dir / "owner", "labelList", os.str());
  write_file(dir / "neighbour", "labelList", ns.str());
  write_file(dir / "boundary", "polyBoundaryMesh", bs.str());
  return dir;
}

}  // namespace porosph::test
