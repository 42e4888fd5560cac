// VTU writer and reader: round trip of every array type, and clear errors for damaged files.
#include <gtest/gtest.h>

#include <fstream>

#include "io/io_error.hpp"
#include "io/vtu.hpp"
#include "support/test_support.hpp"

using namespace porosph;
using porosph::test::TempDir;

TEST(Vtu, RoundTrip) {
  TempDir dir("vtu");
  VtuData d;
  const size_t n = 57;
  std::vector<double> vel(3 * n);
  std::vector<float> rho(n);
  std::vector<int32_t> kind(n);
  std::vector<uint32_t> id(n);
  std::vector<uint8_t> flag(n);
  std::vector<int64_t> big(n);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      d.points.push_back(0.1 * i + c);
      vel[3 * i + c] = -1.0 * i * c;
    }
    rho[i] = 1000.0f + i;
    kind[i] = static_cast<int32_t>(i % 2);
    id[i] = static_cast<uint32_t>(n - i);
    flag[i] = static_cast<uint8_t>(i);
    big[i] = static_cast<int64_t>(i) << 40;
  }
  d.arrays = {make_vtu_array("velocity", 3, vel), make_vtu_array("density", 1, rho), make_vtu_array("kind", 1, kind),
              make_vtu_array("id", 1, id),        make_vtu_array("flag", 1, flag),   make_vtu_array("big", 1, big)};
  write_vtu(dir.path() / "a.vtu", d);
  const VtuData r = read_vtu(dir.path() / "a.vtu");
  ASSERT_EQ(r.size(), n);
  EXPECT_EQ(r.points, d.points);
  ASSERT_EQ(r.arrays.size(), d.arrays.size());
  for (size_t k = 0; k < d.arrays.size(); ++k) {
    EXPECT_EQ(r.arrays[k].name, d.arrays[k].name);
    EXPECT_EQ(r.arrays[k].components, d.arrays[k].components);
    EXPECT_EQ(r.arrays[k].bytes, d.arrays[k].bytes) << d.arrays[k].name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "a.vtu.tmp"));
}

TEST(Vtu, ReadsAsciiArrays) {
  TempDir dir("vtu");
  dir.write("b.vtu", R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
  <UnstructuredGrid><Piece NumberOfPoints="2" NumberOfCells="0">
    <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0  1 2 3</DataArray></Points>
    <PointData><DataArray type="Float64" Name="velocity" NumberOfComponents="3" format="ascii">1 0 0 0 1 0</DataArray>
    </PointData>
  </Piece></UnstructuredGrid>
</VTKFile>
)");
  const VtuData r = read_vtu(dir.path() / "b.vtu");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r.points[5], 3.0);
  EXPECT_EQ(r.find("velocity")->as_double()[4], 1.0);
}

namespace {
std::string read_error(const std::filesystem::path& p) {
  try {
    read_vtu(p);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Vtu, DamagedFilesAreRefusedWithTheirName) {
  TempDir dir("vtu");
  VtuData d;
  d.points = std::vector<double>(300, 1.0);
  d.arrays = {make_vtu_array("density", 1, std::vector<double>(100, 1000.0))};
  write_vtu(dir.path() / "good.vtu", d);
  const auto size = std::filesystem::file_size(dir.path() / "good.vtu");
  std::filesystem::copy(dir.path() / "good.vtu", dir.path() / "cut.vtu");
  std::filesystem::resize_file(dir.path() / "cut.vtu", size - 500);
  std::string msg = read_error(dir.path() / "cut.vtu");
  EXPECT_NE(msg.find("cut.vtu"), std::string::npos) << msg;
  EXPECT_NE(msg.find("truncated"), std::string::npos) << msg;

  dir.write("junk.vtu", "this is not xml");
  msg = read_error(dir.path() / "junk.vtu");
  EXPECT_NE(msg.find("junk.vtu"), std::string::npos);
  EXPECT_NE(msg.find("VTKFile"), std::string::npos) << msg;

  msg = read_error(dir.path() / "absent.vtu");
  EXPECT_NE(msg.find("absent.vtu"), std::string::npos);
}
