#include "generators/grain_arrays.hpp"

#include <array>
#include <cmath>
#include <map>
#include <sstream>

namespace porosph::meshing::gen {

namespace {

struct Basis {
  const char* name;
  int dim;
  double aspect_y;                           // cell height / l (sqrt(3) for the hexagonal cell)
  std::vector<std::array<double, 3>> sites;  // grain centres in units of l
  double touching;                           // solid fraction at contact
};

const Basis& basis(ArrayLattice l) {
  static const double s3 = std::sqrt(3.0);
  // Sites are placed so that as few grains as possible are cut by the cell sides.
  static const std::map<ArrayLattice, Basis> b{
      {ArrayLattice::square, {"square array of discs", 2, 1, {{0.5, 0.5, 0}}, M_PI / 4}},
      {ArrayLattice::hexagonal,
       {"hexagonal array of discs", 2, s3, {{0.5, s3 / 4, 0}, {0, 3 * s3 / 4, 0}}, M_PI / (2 * s3)}},
      {ArrayLattice::sc, {"simple cubic array of spheres", 3, 1, {{0.5, 0.5, 0.5}}, M_PI / 6}},
      {ArrayLattice::bcc, {"body-centred cubic array of spheres", 3, 1, {{0.5, 0.5, 0.5}, {0, 0, 0}}, M_PI * s3 / 8}},
      {ArrayLattice::fcc,
       {"face-centred cubic array of spheres",
        3,
        1,
        {{0.5, 0.5, 0.5}, {0, 0, 0.5}, {0, 0.5, 0}, {0.5, 0, 0}},
        M_PI / (3 * std::sqrt(2.0))}}};
  return b.at(l);
}

}  // namespace

int array_dimension(ArrayLattice l) { return basis(l).dim; }
double touching_fraction(ArrayLattice l) { return basis(l).touching; }

ArrayLattice parse_array_lattice(const std::string& name) {
  static const std::map<std::string, ArrayLattice> names{
      {"square", ArrayLattice::square}, {"hexagonal", ArrayLattice::hexagonal},
      {"hex", ArrayLattice::hexagonal}, {"sc", ArrayLattice::sc},
      {"bcc", ArrayLattice::bcc},       {"fcc", ArrayLattice::fcc}};
  const auto it = names.find(name);
  if (it == names.end())
    throw GeneratorError("unknown array lattice '" + name + "' (square, hexagonal in 2D; sc, bcc, fcc in 3D)");
  return it->second;
}

Pack regular_array(const ArrayOptions& o) {
  const Basis& b = basis(o.lattice);
  if (!(o.cell > 0)) throw GeneratorError("the cell size must be > 0");
  if (!(o.solid_fraction > 0 && o.solid_fraction < b.touching)) {
    std::ostringstream s;
    s << "the solid fraction of a " << b.name << " must lie in (0, " << b.touching << "): above, the grains touch";
    throw GeneratorError(s.str());
  }
  for (int d = 0; d < b.dim; ++d)
    if (o.cells[d] < 1) throw GeneratorError("the number of cells must be >= 1 along every axis");
  Pack p;
  p.dim = b.dim;
  double cell_h = o.cell * b.aspect_y;
  double stretch = 1;
  if (o.dp > 0) {
    auto whole = [&](double len) { return std::abs(len / o.dp - std::round(len / o.dp)) < 1e-6 * len / o.dp; };
    if (!whole(o.cell)) {
      std::ostringstream s;
      s << "the cell side " << o.cell << " is not a whole number of dp = " << o.dp << " (" << o.cell / o.dp << ")";
      throw GeneratorError(s.str());
    }
    if (!whole(cell_h)) {
      const double rounded = std::max(1.0, std::round(cell_h / o.dp)) * o.dp;
      stretch = rounded / cell_h;
      cell_h = rounded;
    }
  }
  const double cell_measure = o.cell * cell_h * (b.dim == 3 ? o.cell : 1.0);
  const double per_grain = o.solid_fraction * cell_measure / static_cast<double>(b.sites.size());
  const double r = b.dim == 2 ? std::sqrt(per_grain / M_PI) : std::cbrt(per_grain * 3 / (4 * M_PI));
  const double side[3] = {o.cell, cell_h, o.cell};
  for (int d = 0; d < 3; ++d) {
    p.min[d] = 0;
    p.max[d] = d < b.dim ? side[d] * o.cells[d] : 0;
    p.periodic[d] = d < b.dim && o.periodic[d];
  }
  // Along a non-periodic axis, sites on the low side of a cell are repeated on the box's high side,
  // so that both ends of the array look alike (periodic axes wrap instead).
  int last[3] = {0, 0, 0};
  for (int d = 0; d < b.dim; ++d) last[d] = o.cells[d] - (p.periodic[d] ? 1 : 0);
  for (int k = 0; k <= last[2]; ++k)
    for (int j = 0; j <= last[1]; ++j)
      for (int i = 0; i <= last[0]; ++i)
        for (const auto& site : b.sites) {
          const int ijk[3] = {i, j, k};
          bool inside = true;
          for (int d = 0; d < b.dim; ++d) inside = inside && (ijk[d] < o.cells[d] || site[d] == 0);
          if (!inside) continue;
          Grain g;
          g.r = r;
          for (int d = 0; d < b.dim; ++d) g.c[d] = ijk[d] * side[d] + site[d] * o.cell * (d == 1 ? stretch : 1.0);
          p.grains.push_back(g);
        }
  std::ostringstream s;
  s << b.name << ", solid fraction " << o.solid_fraction << ", cell side l = " << o.cell << ", " << o.cells[0];
  for (int d = 1; d < b.dim; ++d) s << " x " << o.cells[d];
  s << " cells, grain radius " << r;
  p.description = {s.str()};
  if (stretch != 1) {
    std::ostringstream t;
    t << "cell height rounded to " << cell_h / o.dp << " dp: the array is stretched along y by " << stretch;
    p.description.push_back(t.str());
  }
  std::string per;
  for (int d = 0; d < b.dim; ++d)
    if (p.periodic[d]) per += std::string(per.empty() ? "" : ", ") + "xyz"[d];
  p.description.push_back("periodic along " + (per.empty() ? std::string("no axis") : per) +
                          "; exact solid fraction of the box " + std::to_string(1 - p.porosity()));
  return p;
}

}  // namespace porosph::meshing::gen
