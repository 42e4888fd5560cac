#include "foam_msh.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace porosph::meshing {

namespace {

struct MshElement {
  int type;
  int physical;
  int entity;
  std::vector<int64_t> nodes;  // 1-based file node numbers
};

double signed_area_2d(const MeshedModel& m, const Element& el) {
  double a = 0;
  for (int k = 0; k < el.count; ++k) {
    const double* p = m.node(el.nodes[k]);
    const double* q = m.node(el.nodes[(k + 1) % el.count]);
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

}  // namespace

std::string foam_msh_text(const MeshedModel& m, double thickness, FoamMeshInfo& info) {
  // Physical groups: 1 is the fluid, then the boundary groups in name order.
  std::map<std::string, int> physical;
  for (const auto& e : m.entities) physical[e.group] = 0;
  if (m.dim == 2) physical["frontAndBack"] = 0;
  int next = 2;
  for (auto& [name, id] : physical) id = next++;
  info.patches.clear();
  for (const auto& [name, id] : physical) info.patches.push_back(name);
  info.thickness = m.dim == 2 ? thickness : 0;

  // Only the nodes of fluid cells, renumbered from 1; in 2D a second layer at z = thickness.
  std::vector<int64_t> number(m.nodes.size() / 3, 0);
  std::vector<int32_t> used;
  for (const Element& el : m.fluid)
    for (int k = 0; k < el.count; ++k)
      if (number[el.nodes[k]] == 0) {
        used.push_back(el.nodes[k]);
        number[el.nodes[k]] = static_cast<int64_t>(used.size());
      }
  const int64_t layer = static_cast<int64_t>(used.size());
  auto bottom = [&](int32_t n) { return number[n]; };
  auto top = [&](int32_t n) { return number[n] + layer; };

  std::vector<MshElement> els;
  const int fluid = 1;
  for (const Element& el : m.fluid) {
    MshElement e{0, fluid, 1, {}};
    if (m.dim == 3) {
      e.type = el.type;
      for (int k = 0; k < el.count; ++k) e.nodes.push_back(bottom(el.nodes[k]));
    } else {
      // Extrude along +z; the base must turn counter-clockwise for a positive prism or hexahedron.
      std::vector<int32_t> base(el.nodes.begin(), el.nodes.begin() + el.count);
      if (signed_area_2d(m, el) < 0) std::reverse(base.begin() + 1, base.end());
      e.type = el.count == 3 ? 6 : 5;
      for (int32_t n : base) e.nodes.push_back(bottom(n));
      for (int32_t n : base) e.nodes.push_back(top(n));
      MshElement front{el.count == 3 ? 2 : 3, physical["frontAndBack"], 1, {}};
      MshElement back = front;
      for (int32_t n : base) front.nodes.push_back(bottom(n));
      for (auto it = base.rbegin(); it != base.rend(); ++it) back.nodes.push_back(top(*it));
      els.push_back(front);
      els.push_back(back);
    }
    els.push_back(e);
  }
  info.cells = m.fluid.size();
  for (size_t b = 0; b < m.boundary.size(); ++b) {
    const Element& el = m.boundary[b];
    const BoundaryEntity& be = m.entities[m.boundary_entity[b]];
    MshElement e{0, physical[be.group], be.tag, {}};
    if (m.dim == 3) {
      e.type = el.type;
      for (int k = 0; k < el.count; ++k) e.nodes.push_back(bottom(el.nodes[k]));
    } else {
      e.type = 3;  // the boundary segment swept into a quadrangle
      e.nodes = {bottom(el.nodes[0]), bottom(el.nodes[1]), top(el.nodes[1]), top(el.nodes[0])};
    }
    els.push_back(e);
  }

  std::ostringstream s;
  s.precision(17);
  s << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n" << physical.size() + 1 << "\n";
  s << "3 " << fluid << " \"fluid\"\n";
  for (const auto& [name, id] : physical) s << "2 " << id << " \"" << name << "\"\n";
  s << "$EndPhysicalNames\n$Nodes\n" << (m.dim == 2 ? 2 : 1) * layer << "\n";
  for (int l = 0; l < (m.dim == 2 ? 2 : 1); ++l)
    for (size_t i = 0; i < used.size(); ++i) {
      const double* x = m.node(used[i]);
      s << static_cast<int64_t>(i) + 1 + l * layer << " " << x[0] << " " << x[1] << " "
        << (m.dim == 2 ? l * thickness : x[2]) << "\n";
    }
  s << "$EndNodes\n$Elements\n" << els.size() << "\n";
  int64_t id = 0;
  for (const auto& e : els) {
    s << ++id << " " << e.type << " 2 " << e.physical << " " << e.entity;
    for (int64_t n : e.nodes) s << " " << n;
    s << "\n";
  }
  s << "$EndElements\n";
  return s.str();
}

}  // namespace porosph::meshing
