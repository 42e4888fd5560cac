#include "geo_loader.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "mesh_error.hpp"
#include "simplex_geometry.hpp"

namespace porosph::meshing {

bool is_open_group(const std::string& name) {
  std::string low(name);
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* p : {"inlet", "outlet", "open"})
    if (low.rfind(p, 0) == 0) return true;
  return false;
}

namespace {

constexpr int kExitBadInput = 3;  // what porosph-mesh returns for an input it cannot use

// First-order type code from an element's dimension and corner count (see Element).
int first_order_type(int dim, int corners) {
  static const std::map<std::pair<int, int>, int> types{{{1, 2}, 1}, {{2, 3}, 2}, {{2, 4}, 3}, {{3, 4}, 4},
                                                        {{3, 8}, 5}, {{3, 6}, 6}, {{3, 5}, 7}};
  const auto it = types.find({dim, corners});
  return it == types.end() ? 0 : it->second;
}

// Cells cut into simplices (local corner indices). Hexahedra use the six tetrahedra around the
// diagonal 0-6, prisms the three of the staircase split; any split covers the cell exactly.
const std::vector<std::vector<int>>& simplex_split(int type) {
  static const std::map<int, std::vector<std::vector<int>>> splits{
      {1, {{0, 1}}},
      {2, {{0, 1, 2}}},
      {3, {{0, 1, 2}, {0, 2, 3}}},
      {4, {{0, 1, 2, 3}}},
      {5, {{0, 1, 2, 6}, {0, 1, 5, 6}, {0, 3, 2, 6}, {0, 3, 7, 6}, {0, 4, 5, 6}, {0, 4, 7, 6}}},
      {6, {{0, 1, 2, 5}, {0, 1, 4, 5}, {0, 3, 4, 5}}},
      {7, {{0, 1, 2, 4}, {0, 2, 3, 4}}}};
  return splits.at(type);
}

std::string gmsh_message(const std::string& thrown, const GmshSession& s) {
  const std::string last = s.last_error();
  return thrown.empty() ? (last.empty() ? "unknown gmsh error" : last) : thrown;
}

class Loader {
 public:
  Loader(const LoadOptions& o, GmshSession& s, std::vector<std::string>& w) : opt_(o), session_(s), warn_(w) {}

  MeshedModel run() {
    file_ = opt_.geo.string();
    open_file();
    find_fluid();
    mesh();
    read_nodes();
    read_fluid_cells();
    read_boundary();
    measure_fluid();
    return std::move(m_);
  }

 private:
  const LoadOptions& opt_;
  GmshSession& session_;
  std::vector<std::string>& warn_;
  std::string file_;
  MeshedModel m_;
  std::vector<int> fluid_tags_;
  std::vector<int32_t> node_index_;  // gmsh node tag -> index into m_.nodes

  [[noreturn]] void fail(const std::string& why) const { throw MeshError(file_ + ": " + why); }

  void open_file() {
    std::error_code ec;
    if (!std::filesystem::exists(opt_.geo, ec)) fail("file not found");
    if (std::filesystem::is_directory(opt_.geo, ec)) fail("is a directory, not a .geo file");
    if (!std::ifstream(opt_.geo)) fail("cannot be opened for reading");
    try {
      with_crash_guard("reading '" + file_ + "'", kExitBadInput, [&] { gmsh::open(file_); });
    } catch (const std::string& e) {
      fail("gmsh cannot read it: " + gmsh_message(e, session_));
    }
    // Some parse errors are logged without a throw.
    const std::string last = session_.last_error();
    if (!last.empty()) fail("gmsh cannot read it: " + last);
  }

  void find_fluid() {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups);
    std::string seen;
    for (const auto& [dim, tag] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(dim, tag, name);
      if (!seen.empty()) seen += ", ";
      if (name.empty())
        seen.append("#").append(std::to_string(tag));
      else
        seen.append("\"").append(name).append("\"");
      seen.append(" (dim ").append(std::to_string(dim)).append(")");
      if (name == "fluid" && dim >= 2 && dim >= m_.dim) {
        if (dim > m_.dim) fluid_tags_.clear();
        m_.dim = dim;
        std::vector<int> tags;
        gmsh::model::getEntitiesForPhysicalGroup(dim, tag, tags);
        fluid_tags_.insert(fluid_tags_.end(), tags.begin(), tags.end());
      }
    }
    if (fluid_tags_.empty())
      fail("no Physical Surface or Physical Volume named \"fluid\" (physical groups found: " +
           (seen.empty() ? std::string("none") : seen) + ")");
    gmsh::vectorpair occ;
    gmsh::model::occ::getEntities(occ, m_.dim);
    m_.kernel = occ.empty() ? "built-in" : "OpenCASCADE";
  }

  void mesh() {
    m_.mesh_size = opt_.mesh_size > 0 ? opt_.mesh_size : (m_.dim == 2 ? 1.0 : 2.0) * opt_.dp;
    double v = 0;
    gmsh::option::getNumber("Mesh.MeshSizeMax", v);
    gmsh::option::setNumber("Mesh.MeshSizeMax", std::min(v, m_.mesh_size));
    // Curved walls get at least 16 segments per full turn, so the mesh stays close to the CAD.
    gmsh::option::getNumber("Mesh.MeshSizeFromCurvature", v);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", std::max(v, 16.0));
    gmsh::option::getNumber("Mesh.Algorithm", v);
    if (v == 8) {
      // gmsh 4.8's Frontal-Delaunay for quads dies with SIGSEGV.
      warn_.push_back(file_ + ": Mesh.Algorithm = 8 crashes gmsh 4.8; using 6 (Frontal-Delaunay) instead");
      gmsh::option::setNumber("Mesh.Algorithm", 6);
    }
    gmsh::option::getNumber("Mesh.ElementOrder", v);
    if (v != 1) {
      warn_.push_back(file_ + ": Mesh.ElementOrder = " + std::to_string(static_cast<int>(v)) +
                      " ignored: particles and the OpenFOAM mesh need first-order elements");
      gmsh::option::setNumber("Mesh.ElementOrder", 1);
    }
    // A meshing error thrown inside gmsh's OpenMP loops would abort the process: have it logged only.
    gmsh::option::setNumber("General.AbortOnError", 0);
    try {
      with_crash_guard("meshing '" + file_ + "'", kExitBadInput, [&] { gmsh::model::mesh::generate(m_.dim); });
    } catch (const std::string& e) {
      fail("gmsh cannot mesh it: " + gmsh_message(e, session_));
    }
    gmsh::option::setNumber("General.AbortOnError", 2);
    const std::string last = session_.last_error();
    if (!last.empty()) fail("gmsh cannot mesh it: " + last);
  }

  void read_nodes() {
    std::vector<std::size_t> tags;
    std::vector<double> xyz, param;
    gmsh::model::mesh::getNodes(tags, xyz, param, -1, -1, false, false);
    if (tags.empty()) fail("gmsh made no mesh nodes");
    const size_t max_tag = *std::max_element(tags.begin(), tags.end());
    node_index_.assign(max_tag + 1, -1);
    m_.nodes = xyz;
    for (size_t i = 0; i < tags.size(); ++i) node_index_[tags[i]] = static_cast<int32_t>(i);
    for (int d = 0; d < 3; ++d) {
      m_.box_min[d] = 1e300;
      m_.box_max[d] = -1e300;
    }
    for (size_t i = 0; i < tags.size(); ++i)
      for (int d = 0; d < 3; ++d) {
        m_.box_min[d] = std::min(m_.box_min[d], xyz[3 * i + d]);
        m_.box_max[d] = std::max(m_.box_max[d], xyz[3 * i + d]);
      }
    // CAD kernels leave round-off (1e-17) on box corners: snap them to a clean grid far below any dp.
    const double extent0 =
        std::max({m_.box_max[0] - m_.box_min[0], m_.box_max[1] - m_.box_min[1], m_.box_max[2] - m_.box_min[2]});
    const double q = 1e-12 * extent0;
    for (int d = 0; d < 3; ++d) {
      m_.box_min[d] = std::round(m_.box_min[d] / q) * q + 0.0;  // + 0.0: no negative zero
      m_.box_max[d] = std::round(m_.box_max[d] / q) * q + 0.0;
    }
    if (m_.dim == 2) {
      const double extent = std::max(m_.box_max[0] - m_.box_min[0], m_.box_max[1] - m_.box_min[1]);
      if (m_.box_max[2] - m_.box_min[2] > 1e-9 * extent)
        fail("a 2D model (Physical Surface \"fluid\") must lie in a plane z = const; it spans z in [" +
             std::to_string(m_.box_min[2]) + ", " + std::to_string(m_.box_max[2]) + "]");
      m_.plane_z = m_.box_min[2];
      for (size_t i = 0; i < tags.size(); ++i) m_.nodes[3 * i + 2] = 0;
      m_.box_min[2] = m_.box_max[2] = 0;
    }
  }

  // The elements of one entity as first-order Elements.
  std::vector<Element> elements_of(int dim, int tag) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> etags, ntags;
    gmsh::model::mesh::getElements(types, etags, ntags, dim, tag);
    std::vector<Element> out;
    for (size_t t = 0; t < types.size(); ++t) {
      std::string name;
      int edim = 0, order = 0, nn = 0, corners = 0;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(types[t], name, edim, order, nn, local, corners);
      if (edim != dim) continue;  // points embedded in a curve, etc.
      const int type = first_order_type(edim, corners);
      if (type == 0) fail("unsupported mesh element type '" + name + "' in entity " + std::to_string(tag));
      for (size_t e = 0; e < etags[t].size(); ++e) {
        Element el;
        el.type = type;
        el.count = corners;
        for (int k = 0; k < corners; ++k) el.nodes[k] = node_index_.at(ntags[t][e * nn + k]);
        out.push_back(el);
      }
    }
    return out;
  }

  void read_fluid_cells() {
    for (int tag : fluid_tags_) {
      for (const Element& el : elements_of(m_.dim, tag)) {
        m_.fluid.push_back(el);
        for (const auto& s : simplex_split(el.type))
          for (int k : s) m_.simplices.push_back(el.nodes[k]);
      }
    }
    if (m_.fluid.empty()) fail("gmsh made no elements in the \"fluid\" region (is it empty?)");
  }

  bool on_box_side(const std::vector<Element>& els, int axis, bool at_max) const {
    const double extent =
        std::max({m_.box_max[0] - m_.box_min[0], m_.box_max[1] - m_.box_min[1], m_.box_max[2] - m_.box_min[2]});
    const double plane = at_max ? m_.box_max[axis] : m_.box_min[axis];
    for (const Element& el : els)
      for (int k = 0; k < el.count; ++k)
        if (std::abs(m_.node(el.nodes[k])[axis] - plane) > 1e-7 * extent) return false;
    return !els.empty();
  }

  // "xmin", "ymax", ... when the entity lies in a side of the model's box, else "".
  std::string box_side(const std::vector<Element>& els) const {
    for (int d = 0; d < m_.dim; ++d)
      for (bool hi : {false, true})
        if (on_box_side(els, d, hi)) return std::string(1, "xyz"[d]) + (hi ? "max" : "min");
    return "";
  }

  std::string physical_name(int dim, int tag) const {
    std::vector<int> groups;
    gmsh::model::getPhysicalGroupsForEntity(dim, tag, groups);
    for (int g : groups) {
      std::string name;
      gmsh::model::getPhysicalName(dim, g, name);
      if (!name.empty()) return name;
    }
    return "";
  }

  // gmsh's periodic pairs among the boundary entities: both sides of each pair, with the axis of the
  // translation that maps one onto the other.
  std::map<int, int> periodic_axes(const gmsh::vectorpair& boundary) {
    std::map<int, int> axis_of;
    for (const auto& [dim, tag] : boundary) {
      int master = tag;
      // getPeriodicNodes appends to its outputs in gmsh 4.8: fresh vectors for each call.
      std::vector<std::size_t> nodes, master_nodes;
      std::vector<double> affine;
      gmsh::model::mesh::getPeriodicNodes(dim, tag, master, nodes, master_nodes, affine);
      if (master == tag || affine.size() != 16) continue;
      const double t[3] = {affine[3], affine[7], affine[11]};
      int axis = 0;
      for (int d = 1; d < 3; ++d)
        if (std::abs(t[d]) > std::abs(t[axis])) axis = d;
      const double off = std::abs(t[(axis + 1) % 3]) + std::abs(t[(axis + 2) % 3]);
      if (!(std::abs(t[axis]) > 0) || off > 1e-9 * std::abs(t[axis])) {
        warn_.push_back(file_ + ": periodic curve/surface " + std::to_string(tag) +
                        " is not a translation along x, y or z; treated as a wall");
        continue;
      }
      axis_of[tag] = axis;
      axis_of[master] = axis;
    }
    return axis_of;
  }

  void read_boundary() {
    gmsh::vectorpair fluid, boundary;
    for (int t : fluid_tags_) fluid.emplace_back(m_.dim, t);
    gmsh::model::getBoundary(fluid, boundary, true, false, false);
    for (auto& dt : boundary) dt.second = std::abs(dt.second);
    std::sort(boundary.begin(), boundary.end());
    boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
    const std::map<int, int> periodic = periodic_axes(boundary);

    // Node -> fluid cells, to find the cell behind each boundary element (the fluid side).
    const size_t nn = m_.nodes.size() / 3;
    std::vector<int32_t> start(nn + 1, 0), cells;
    for (const Element& el : m_.fluid)
      for (int k = 0; k < el.count; ++k) ++start[el.nodes[k] + 1];
    for (size_t i = 0; i < nn; ++i) start[i + 1] += start[i];
    cells.resize(start[nn]);
    std::vector<int32_t> fill(start.begin(), start.end() - 1);
    for (size_t c = 0; c < m_.fluid.size(); ++c)
      for (int k = 0; k < m_.fluid[c].count; ++k) cells[fill[m_.fluid[c].nodes[k]]++] = static_cast<int32_t>(c);

    for (const auto& [dim, tag] : boundary) {
      const std::vector<Element> els = elements_of(dim, tag);
      BoundaryEntity be;
      be.tag = tag;
      const std::string side = box_side(els);
      const std::string named = physical_name(dim, tag);
      be.group = !named.empty() ? named : !side.empty() ? side : "walls";
      if (periodic.count(tag)) {
        be.role = BoundaryRole::periodic;
        be.periodic_axis = periodic.at(tag);
      } else if (!side.empty() && opt_.periodic[side[0] - 'x']) {
        be.role = BoundaryRole::periodic;
        be.periodic_axis = side[0] - 'x';
      } else {
        be.role = is_open_group(be.group) ? BoundaryRole::open : BoundaryRole::wall;
      }
      const int entity = static_cast<int>(m_.entities.size());
      m_.entities.push_back(be);
      for (const Element& el : els) {
        const int32_t cell = fluid_cell_behind(el, start, cells);
        if (cell < 0) {
          warn_.push_back(file_ + ": a boundary element of entity " + std::to_string(tag) +
                          " touches no fluid cell; skipped");
          continue;
        }
        m_.boundary.push_back(el);
        m_.boundary_entity.push_back(entity);
        add_facets(el, m_.fluid[cell], entity);
      }
    }
  }

  int32_t fluid_cell_behind(const Element& el, const std::vector<int32_t>& start,
                            const std::vector<int32_t>& cells) const {
    for (int32_t i = start[el.nodes[0]]; i < start[el.nodes[0] + 1]; ++i) {
      const Element& c = m_.fluid[cells[i]];
      bool all = true;
      for (int k = 0; k < el.count && all; ++k)
        all = std::find(c.nodes.begin(), c.nodes.begin() + c.count, el.nodes[k]) != c.nodes.begin() + c.count;
      if (all) return cells[i];
    }
    return -1;
  }

  // The boundary element as facets (segments or triangles), each with its normal turned to the side of
  // the fluid cell behind it.
  void add_facets(const Element& el, const Element& cell, int entity) {
    double g_cell[3] = {0, 0, 0};
    for (int k = 0; k < cell.count; ++k)
      for (int d = 0; d < 3; ++d) g_cell[d] += m_.node(cell.nodes[k])[d] / cell.count;
    for (const auto& s : simplex_split(el.type)) {
      const double* a = m_.node(el.nodes[s[0]]);
      const double* b = m_.node(el.nodes[s[1]]);
      double n[3], g[3];
      if (m_.dim == 2) {
        n[0] = -(b[1] - a[1]);
        n[1] = b[0] - a[0];
        n[2] = 0;
        for (int d = 0; d < 3; ++d) g[d] = 0.5 * (a[d] + b[d]);
      } else {
        const double* c = m_.node(el.nodes[s[2]]);
        double ab[3], ac[3];
        geom::sub(b, a, ab);
        geom::sub(c, a, ac);
        geom::cross(ab, ac, n);
        for (int d = 0; d < 3; ++d) g[d] = (a[d] + b[d] + c[d]) / 3;
      }
      if (!geom::normalise(n)) continue;  // degenerate facet
      double to_cell[3];
      geom::sub(g_cell, g, to_cell);
      if (geom::dot(to_cell, n) < 0)
        for (double& x : n) x = -x;
      for (int k : s) m_.facets.push_back(el.nodes[k]);
      m_.facet_entity.push_back(entity);
      m_.facet_normal.insert(m_.facet_normal.end(), n, n + 3);
    }
  }

  // Area or volume of the fluid region: exact from OpenCASCADE, else the sum over the mesh cells.
  void measure_fluid() {
    double cad = 0;
    try {
      for (int t : fluid_tags_) {
        double mass = 0;
        gmsh::model::occ::getMass(m_.dim, t, mass);
        cad += mass;
      }
      if (cad > 0) {
        m_.fluid_measure = cad;
        m_.fluid_measure_source = "CAD";
        return;
      }
    } catch (const std::string&) {
      // Not an OpenCASCADE model.
    }
    const int nv = m_.dim + 1;
    double sum = 0;
    for (size_t s = 0; s < m_.simplices.size() / nv; ++s) {
      const double* a = m_.node(m_.simplices[s * nv]);
      double e[3][3];
      for (int k = 1; k < nv; ++k) geom::sub(m_.node(m_.simplices[s * nv + k]), a, e[k - 1]);
      if (m_.dim == 2) {
        sum += 0.5 * std::abs(e[0][0] * e[1][1] - e[0][1] * e[1][0]);
      } else {
        double c[3];
        geom::cross(e[1], e[2], c);
        sum += std::abs(geom::dot(e[0], c)) / 6;
      }
    }
    m_.fluid_measure = sum;
    m_.fluid_measure_source = "mesh";
  }
};

}  // namespace

MeshedModel load_geo(const LoadOptions& o, GmshSession& session, std::vector<std::string>& warnings) {
  return Loader(o, session, warnings).run();
}

}  // namespace porosph::meshing
