// foamTools' polyMesh reader and geometry: list forms, clear errors naming the file, cell centres and
// volumes on meshes whose answer is known.
#include <gtest/gtest.h>

#include <cmath>

#include "foam_reader.hpp"
#include "io/io_error.hpp"
#include "mesh_geometry.hpp"
#include "poly_mesh.hpp"
#include "support/block_poly_mesh.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using namespace porosph::foam;
using porosph::test::BlockMeshSpec;
using porosph::test::TempDir;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}
const char* kHeader = "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class labelList;\n    object x;\n}\n";
}  // namespace

TEST(FoamReader, ListFormsAndComments) {
  TempDir dir("foam");
  const auto p = dir.write(
      "l", std::string(kHeader) + "/* block\n comment */ 3 // size\n(\n 4 5\n 6 )\n 2{7}\n 2((1 2 3) (4 5e-3 -6))\n");
  FoamReader r(p);
  EXPECT_EQ(r.header_value("class"), "labelList");
  EXPECT_EQ(r.label_list(), (std::vector<int64_t>{4, 5, 6}));
  EXPECT_EQ(r.label_list(), (std::vector<int64_t>{7, 7}));
  const auto v = r.vector_list();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_DOUBLE_EQ(v[1][1], 5e-3);
  EXPECT_DOUBLE_EQ(v[1][2], -6);
  EXPECT_TRUE(r.at_end());
}

TEST(FoamReader, ErrorsNameTheFileAndLine) {
  TempDir dir("foam");
  const auto short_list = dir.write("short", std::string(kHeader) + "3\n(\n1\n2\n)\n");
  const std::string e1 = error_of([&] { FoamReader(short_list).label_list(); });
  EXPECT_NE(e1.find(short_list.string() + ":12"), std::string::npos) << e1;
  EXPECT_NE(e1.find("2 entries, its size says 3"), std::string::npos) << e1;

  const auto binary = dir.write("bin", "FoamFile { format binary; class labelList; }\n3(1 2 3)\n");
  EXPECT_NE(error_of([&] { FoamReader r(binary); }).find("only ascii"), std::string::npos);
  EXPECT_NE(error_of([&] { FoamReader r(dir.path() / "missing"); }).find("missing: cannot open"), std::string::npos);
  const auto no_header = dir.write("nohead", "3(1 2 3)\n");
  EXPECT_NE(error_of([&] { FoamReader r(no_header); }).find("no FoamFile header"), std::string::npos);
  const auto word = dir.write("word", std::string(kHeader) + "2(1 x)\n");
  EXPECT_NE(error_of([&] { FoamReader(word).label_list(); }).find("expected a label"), std::string::npos);
}

TEST(PolyMesh, ReadsABlockMeshAndItsPatches) {
  TempDir dir("foam");
  BlockMeshSpec spec;
  spec.cells = {4, 3, 2};
  test::write_block_poly_mesh(dir.path(), spec);
  const PolyMesh m = read_poly_mesh(dir.path());
  EXPECT_EQ(m.n_cells, 24u);
  EXPECT_EQ(m.points.size(), 5u * 4u * 3u);
  EXPECT_EQ(m.n_internal_faces(), 3u * 3u * 2u + 4u * 2u * 2u + 4u * 3u * 1u);
  ASSERT_EQ(m.patches.size(), 6u);
  EXPECT_EQ(m.patches[2].name, "ymin");
  EXPECT_EQ(m.patches[2].type, "wall");
  EXPECT_EQ(m.patches[5].start + m.patches[5].size, m.n_faces());
}

TEST(PolyMesh, InconsistentFilesAreRefusedWithTheirName) {
  TempDir dir("foam");
  test::write_block_poly_mesh(dir.path(), {});
  const auto pm = dir.path() / "constant" / "polyMesh";
  // owner with one entry too few
  dir.write("constant/polyMesh/owner", std::string(kHeader) + "3(0 0 1)\n");
  std::string e = error_of([&] { read_poly_mesh(dir.path()); });
  EXPECT_NE(e.find((pm / "owner").string()), std::string::npos) << e;
  EXPECT_NE(e.find("owners for"), std::string::npos) << e;

  test::write_block_poly_mesh(dir.path(), {});
  dir.write("constant/polyMesh/faces", "FoamFile { format ascii; class faceList; }\n1(4(0 1 2 999))\n");
  e = error_of([&] { read_poly_mesh(dir.path()); });
  EXPECT_NE(e.find((pm / "faces").string()), std::string::npos) << e;
  EXPECT_NE(e.find("uses point 999"), std::string::npos) << e;

  test::write_block_poly_mesh(dir.path(), {});
  dir.write("constant/polyMesh/boundary", std::string(kHeader) + "1(walls { type wall; nFaces 3; startFace 0; })\n");
  e = error_of([&] { read_poly_mesh(dir.path()); });
  EXPECT_NE(e.find((pm / "boundary").string()), std::string::npos) << e;

  std::filesystem::remove(pm / "points");
  e = error_of([&] { read_poly_mesh(dir.path()); });
  EXPECT_NE(e.find((pm / "points").string() + ": cannot open"), std::string::npos) << e;
  EXPECT_NE(error_of([&] { read_poly_mesh(dir.path() / "nowhere"); }).find("nowhere"), std::string::npos);
}

TEST(MeshGeometry, BlockCellsHaveTheirCentresAndVolumes) {
  TempDir dir("foam");
  BlockMeshSpec spec;
  spec.cells = {5, 4, 3};
  spec.lo = {-1, 0, 2};
  spec.hi = {1.5, 2, 2.3};
  test::write_block_poly_mesh(dir.path(), spec);
  const PolyMesh m = read_poly_mesh(dir.path());
  const MeshGeometry g = compute_geometry(m);
  const double dx = 0.5, dy = 0.5, dz = 0.1;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) {
        const size_t c = (k * 4 + j) * 5 + i;
        EXPECT_NEAR(g.cell_centres[c][0], -1 + (i + 0.5) * dx, 1e-14);
        EXPECT_NEAR(g.cell_centres[c][1], (j + 0.5) * dy, 1e-14);
        EXPECT_NEAR(g.cell_centres[c][2], 2 + (k + 0.5) * dz, 1e-14);
        EXPECT_NEAR(g.cell_volumes[c], dx * dy * dz, 1e-15);
      }
  // boundary area vectors point out of the domain
  for (const Patch& p : m.patches)
    for (size_t f = p.start; f < p.start + p.size; ++f) {
      const auto& c = g.face_centres[f];
      const auto& a = g.face_areas[f];
      const double out = (c[0] - 0.25) * a[0] + (c[1] - 1) * a[1] + (c[2] - 2.15) * a[2];
      EXPECT_GT(out, 0) << p.name;
    }
}

TEST(MeshGeometry, ShearedCellsHaveTheCentreOfTheirVertices) {
  // A shear keeps faces planar and cells parallelepipeds, whose centroid is the mean of the 8 corners.
  TempDir dir("foam");
  BlockMeshSpec spec;
  spec.cells = {3, 3, 2};
  spec.map = [](std::array<double, 3> p) { return std::array<double, 3>{p[0] + 0.3 * p[1] + 0.1 * p[2], p[1], p[2]}; };
  test::write_block_poly_mesh(dir.path(), spec);
  const PolyMesh m = read_poly_mesh(dir.path());
  const MeshGeometry g = compute_geometry(m);
  double total = 0;
  for (size_t c = 0; c < m.n_cells; ++c) {
    const int i = c % 3, j = (c / 3) % 3, k = static_cast<int>(c / 9);
    const double y = (j + 0.5) / 3.0, z = (k + 0.5) * 0.05;
    EXPECT_NEAR(g.cell_centres[c][0], (i + 0.5) / 3.0 + 0.3 * y + 0.1 * z, 1e-14);
    EXPECT_NEAR(g.cell_centres[c][1], y, 1e-14);
    total += g.cell_volumes[c];
  }
  EXPECT_NEAR(total, 0.1, 1e-15);  // a shear keeps the volume
}

TEST(MeshGeometry, InsideOutCellsAreRefused) {
  TempDir dir("foam");
  BlockMeshSpec spec;
  spec.map = [](std::array<double, 3> p) { return std::array<double, 3>{-p[0], p[1], p[2]}; };  // a mirror
  test::write_block_poly_mesh(dir.path(), spec);
  const std::string e = error_of([&] { compute_geometry(read_poly_mesh(dir.path())); });
  EXPECT_NE(e.find("inside-out"), std::string::npos) << e;
}
