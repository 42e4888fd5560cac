#include "particle_files.hpp"

#include <cctype>

#include "io/vtu.hpp"

namespace porosph::meshing {

std::string wall_file_name(const std::string& group) {
  std::string s = "wall_";
  for (unsigned char c : group) s += std::isalnum(c) || c == '-' || c == '_' ? static_cast<char>(c) : '_';
  return s + ".vtu";
}

std::vector<std::string> write_particle_files(const ParticleSample& s, StagedDirectory& out) {
  std::vector<std::string> names;
  {
    VtuData f;
    f.points = s.fluid;
    f.arrays.push_back(make_vtu_array("kind", 1, std::vector<int32_t>(s.fluid_count(), 0)));
    write_vtu(out.file("fluid.vtu"), f);
    names.push_back("fluid.vtu");
  }
  VtuData all;
  all.points = s.fluid;
  std::vector<int32_t> kind(s.fluid_count(), 0), group(s.fluid_count(), -1);
  std::vector<double> normal(3 * s.fluid_count(), 0.0), distance(s.fluid_count(), 0.0);
  for (size_t g = 0; g < s.walls.size(); ++g) {
    const WallGroup& w = s.walls[g];
    VtuData f;
    f.points = w.position;
    f.arrays.push_back(make_vtu_array("kind", 1, std::vector<int32_t>(w.size(), 1)));
    f.arrays.push_back(make_vtu_array("normal", 3, w.normal));
    f.arrays.push_back(make_vtu_array("wall_distance", 1, w.distance));
    const std::string name = wall_file_name(w.name);
    write_vtu(out.file(name), f);
    names.push_back(name);
    all.points.insert(all.points.end(), w.position.begin(), w.position.end());
    kind.insert(kind.end(), w.size(), 1);
    group.insert(group.end(), w.size(), static_cast<int32_t>(g));
    normal.insert(normal.end(), w.normal.begin(), w.normal.end());
    distance.insert(distance.end(), w.distance.begin(), w.distance.end());
  }
  all.arrays.push_back(make_vtu_array("kind", 1, kind));
  all.arrays.push_back(make_vtu_array("group", 1, group));
  all.arrays.push_back(make_vtu_array("normal", 3, normal));
  all.arrays.push_back(make_vtu_array("wall_distance", 1, distance));
  write_vtu(out.file("particles.vtu"), all);
  names.push_back("particles.vtu");
  return names;
}

}  // namespace porosph::meshing
