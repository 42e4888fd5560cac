#pragma once
// VTK XML UnstructuredGrid (.vtu) of particles: points, one vertex cell per point, point arrays.
// The writer uses raw appended binary (UInt64 headers); the reader takes that and ASCII arrays, which
// covers what PoroSPH and its meshing tool write and hand-made test files.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace porosph {

enum class VtkType { Float64, Float32, Int64, Int32, UInt32, UInt8 };

struct VtuArray {
  std::string name;
  VtkType type = VtkType::Float64;
  int components = 1;
  std::vector<unsigned char> bytes;

  size_t tuples() const;
  std::vector<double> as_double() const;  // any numeric type, converted
};

struct VtuData {
  std::vector<double> points;  // 3 per point
  std::vector<VtuArray> arrays;

  size_t size() const { return points.size() / 3; }
  const VtuArray* find(const std::string& name) const;
};

template <class T>
VtuArray make_vtu_array(const std::string& name, int components, const std::vector<T>& values);

void write_vtu(const std::filesystem::path& path, const VtuData& data);  // atomic
VtuData read_vtu(const std::filesystem::path& path);                     // IoError on any problem

}  // namespace porosph
