#include "geometry_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "simplex_geometry.hpp"

namespace porosph::meshing {

namespace {

constexpr size_t kMaxListed = 8;  // places listed per kind of warning

std::string where(const double x[3], int dim) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << x[0] << ", " << x[1];
  if (dim == 3) s << ", " << x[2];
  s << ")";
  return s.str();
}

std::string in_dp(double len, double dp) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << len / dp << " dp";
  return s.str();
}

// Connected pieces of wall or open boundary (entities joined where they share a node: CAD kernels split
// one grain's outline at seams and intersections) whose bounding box is smaller than dp.
void small_features(const MeshedModel& m, const ParticleSample& s, const std::string& file,
                    std::vector<std::string>& out) {
  const double dp = s.lattice.dp;
  const int nv = m.dim;
  std::vector<int> parent(m.entities.size());
  for (size_t e = 0; e < parent.size(); ++e) parent[e] = static_cast<int>(e);
  auto root = [&](int e) {
    while (parent[e] != e) e = parent[e] = parent[parent[e]];
    return e;
  };
  std::map<int32_t, int> entity_of_node;
  for (size_t f = 0; f < m.facet_count(); ++f) {
    if (m.entities[m.facet_entity[f]].role == BoundaryRole::periodic) continue;
    for (int k = 0; k < nv; ++k) {
      const auto [it, fresh] = entity_of_node.try_emplace(m.facets[f * nv + k], m.facet_entity[f]);
      if (!fresh) parent[root(it->second)] = root(m.facet_entity[f]);
    }
  }
  std::vector<double> lo(3 * m.entities.size(), 1e300), hi(3 * m.entities.size(), -1e300);
  std::vector<std::string> tags(m.entities.size());
  for (size_t f = 0; f < m.facet_count(); ++f) {
    if (m.entities[m.facet_entity[f]].role == BoundaryRole::periodic) continue;
    const int c = root(m.facet_entity[f]);
    for (int k = 0; k < nv; ++k)
      for (int d = 0; d < 3; ++d) {
        const double x = m.node(m.facets[f * nv + k])[d];
        lo[3 * c + d] = std::min(lo[3 * c + d], x);
        hi[3 * c + d] = std::max(hi[3 * c + d], x);
      }
  }
  for (size_t e = 0; e < m.entities.size(); ++e)
    if (m.entities[e].role != BoundaryRole::periodic) {
      std::string& t = tags[root(static_cast<int>(e))];
      t += (t.empty() ? "" : ", ") + std::to_string(m.entities[e].tag);
    }
  size_t found = 0;
  for (size_t c = 0; c < m.entities.size(); ++c) {
    if (root(static_cast<int>(c)) != static_cast<int>(c) || lo[3 * c] > hi[3 * c]) continue;
    double extent = 0, centre[3];
    for (int d = 0; d < 3; ++d) {
      extent = std::max(extent, hi[3 * c + d] - lo[3 * c + d]);
      centre[d] = 0.5 * (lo[3 * c + d] + hi[3 * c + d]);
    }
    if (extent >= dp) continue;
    if (found++ < kMaxListed)
      out.push_back(file + ": '" + m.entities[c].group + "' boundary near " + where(centre, m.dim) + " (" +
                    (m.dim == 2 ? "curves " : "surfaces ") + tags[c] + ") spans " + in_dp(extent, dp) +
                    ": smaller than dp, the particles do not resolve it");
  }
  if (found > kMaxListed)
    out.push_back(file + ": " + std::to_string(found - kMaxListed) + " more boundary pieces smaller than dp");
}

// Pairs of wall nodes closer than 2h whose normals (into the fluid) face each other along the line
// joining them: the fluid between them is a throat narrower than the kernel support.
void narrow_throats(const MeshedModel& m, const ParticleSample& s, const std::string& file,
                    std::vector<std::string>& out) {
  const double support = 2 * s.h, dp = s.lattice.dp;
  const int nv = m.dim;
  std::map<int32_t, std::array<double, 3>> normal;
  for (size_t f = 0; f < m.facet_count(); ++f) {
    if (m.entities[m.facet_entity[f]].role != BoundaryRole::wall) continue;
    for (int k = 0; k < nv; ++k) {
      auto& n = normal[m.facets[f * nv + k]];
      for (int d = 0; d < 3; ++d) n[d] += m.facet_normal[3 * f + d];
    }
  }
  struct Node {
    int64_t cell;
    int32_t id;
    double n[3];
  };
  double period[3] = {0, 0, 0};
  for (int d = 0; d < m.dim; ++d)
    if (s.lattice.periodic[d]) period[d] = m.box_max[d] - m.box_min[d];
  std::vector<Node> nodes;
  const int64_t ncell = 1 << 20;  // per axis; keys only need to be distinct for nearby cells
  auto cell_of = [&](const double* x, int64_t c[3]) {
    for (int d = 0; d < 3; ++d)
      c[d] = d < m.dim ? static_cast<int64_t>(std::floor((x[d] - m.box_min[d]) / support)) : 0;
  };
  auto key = [&](const int64_t c[3]) { return (c[0] + ncell) + 2 * ncell * ((c[1] + ncell) + 2 * ncell * c[2]); };
  for (auto& [id, n] : normal) {
    Node nd{0, id, {n[0], n[1], n[2]}};
    if (!geom::normalise(nd.n)) continue;
    int64_t c[3];
    cell_of(m.node(id), c);
    nd.cell = key(c);
    nodes.push_back(nd);
  }
  std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.cell < b.cell; });
  auto first_in = [&](int64_t k) {
    return std::lower_bound(nodes.begin(), nodes.end(), k, [](const Node& a, int64_t v) { return a.cell < v; });
  };
  // Narrowest gap per cell of the midpoint: fluid throats (normals facing each other) and solids thinner
  // than the support (normals back to back: fluid on both sides would interact through the solid).
  using Places = std::map<int64_t, std::pair<double, std::array<double, 3>>>;
  Places throats, thin;
  const double cosine = 0.8;
  for (const Node& a : nodes) {
    const double* xa = m.node(a.id);
    int64_t c[3];
    cell_of(xa, c);
    int64_t o[3];
    const int oz = m.dim == 3 ? 1 : 0;
    for (o[2] = -oz; o[2] <= oz; ++o[2])
      for (o[1] = -1; o[1] <= 1; ++o[1])
        for (o[0] = -1; o[0] <= 1; ++o[0]) {
          int64_t cc[3] = {c[0] + o[0], c[1] + o[1], c[2] + o[2]};
          for (int d = 0; d < m.dim; ++d) {
            // Across a periodic side the neighbour cell is at the other end.
            const int64_t nc = period[d] > 0 ? static_cast<int64_t>(std::ceil(period[d] / support)) : 0;
            if (nc > 0) cc[d] = ((cc[d] % nc) + nc) % nc;
          }
          for (auto it = first_in(key(cc)); it != nodes.end() && it->cell == key(cc); ++it) {
            if (it->id <= a.id) continue;
            double u[3];
            geom::sub(m.node(it->id), xa, u);
            for (int d = 0; d < 3; ++d)
              if (period[d] > 0) u[d] -= period[d] * std::round(u[d] / period[d]);
            const double gap = geom::norm(u);
            if (!(gap > 0) || gap >= support) continue;
            const double ca = geom::dot(a.n, u) / gap, cb = -geom::dot(it->n, u) / gap;
            Places* places = ca >= cosine && cb >= cosine ? &throats : ca <= -cosine && cb <= -cosine ? &thin : nullptr;
            if (!places) continue;
            double mid[3];
            for (int d = 0; d < 3; ++d) mid[d] = xa[d] + 0.5 * u[d];
            int64_t mc[3];
            cell_of(mid, mc);
            auto& t = places->try_emplace(key(mc), gap * 2, std::array<double, 3>{}).first->second;
            if (gap < t.first) t = {gap, {mid[0], mid[1], mid[2]}};
          }
        }
  }
  auto report = [&](const Places& places, const std::string& what, const std::string& consequence) {
    std::vector<std::pair<double, std::array<double, 3>>> list;
    for (auto& [k, t] : places) list.push_back(t);
    std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    // One warning per place: narrowest first, dropping any within 2h of one already kept.
    std::vector<std::pair<double, std::array<double, 3>>> kept;
    for (const auto& c : list) {
      bool near = false;
      for (const auto& k : kept) near = near || geom::dist2(c.second.data(), k.second.data()) < support * support;
      if (!near) kept.push_back(c);
    }
    list = std::move(kept);
    for (size_t i = 0; i < list.size() && i < kMaxListed; ++i)
      out.push_back(file + ": " + what + " " + in_dp(list[i].first, dp) + " wide near " +
                    where(list[i].second.data(), m.dim) +
                    ": narrower than the kernel support 2h = " + in_dp(support, dp) + consequence);
    if (list.size() > kMaxListed)
      out.push_back(file + ": " + std::to_string(list.size() - kMaxListed) + " more places with a " + what +
                    " narrower than 2h");
  };
  report(throats, "pore throat", "");
  report(thin, "solid", " (fluid on both sides interacts through it)");
}

}  // namespace

std::vector<std::string> check_geometry(const MeshedModel& m, const ParticleSample& s, const std::string& file) {
  std::vector<std::string> out;
  small_features(m, s, file, out);
  narrow_throats(m, s, file, out);
  for (const auto& g : s.empty_groups)
    out.push_back(file + ": wall group '" + g + "' got no particle (is it smaller than dp, or not next to fluid?)");
  return out;
}

}  // namespace porosph::meshing
