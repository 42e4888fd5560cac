#include "mesh_report.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "particle_files.hpp"

namespace porosph::meshing {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  std::string t = s.str();
  // TOML and JSON both want a digit after the point; keep integers recognisably floating.
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

std::string vec(const double* v, int dim) {
  std::string s = "[";
  for (int d = 0; d < dim; ++d) s += (d ? ", " : "") + num(v[d]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

std::vector<std::string> periodic_axes(const Lattice& lat) {
  std::vector<std::string> out;
  for (int d = 0; d < lat.dim; ++d)
    if (lat.periodic[d]) out.push_back(std::string(1, "xyz"[d]));
  return out;
}

std::string list(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + quoted(items[i]);
  return s + "]";
}

void domain(const Lattice& lat, double lo[3], double hi[3]) {
  for (int d = 0; d < 3; ++d) {
    lo[d] = lat.origin[d];
    hi[d] = lat.max(d);
  }
}

}  // namespace

std::string case_snippet(const MeshReport& r) {
  const ParticleSample& s = r.sample;
  const Lattice& lat = s.lattice;
  double lo[3], hi[3];
  domain(lat, lo, hi);
  std::ostringstream t;
  t << "# Written by porosph-mesh from " << r.geo << ".\n"
    << "# The entries a case.toml needs for these particles: paste them into it (file paths are relative\n"
    << "# to this directory; adjust them if the case lives elsewhere). The domain holds every particle.\n"
    << "# The case needs [case] dimension = " << r.dim << ".\n\n"
    << "[domain]\nmin = " << vec(lo, r.dim) << "\nmax = " << vec(hi, r.dim) << "\n";
  if (!periodic_axes(lat).empty()) t << "periodic = " << list(periodic_axes(lat)) << "\n";
  t << "\n[particles]\ndp = " << num(lat.dp) << "\nh_over_dp = " << num(s.h / lat.dp) << "\n\n"
    << "[[fluid]]\nfile = \"fluid.vtu\"\n";
  const double zero[3] = {0, 0, 0};
  for (const auto& w : s.walls)
    t << "\n[[wall]]\nname = " << quoted(w.name) << "\nfile = " << quoted(wall_file_name(w.name))
      << "\nvelocity = " << vec(zero, r.dim) << "\n";
  return t.str();
}

std::string summary_json(const MeshReport& r) {
  const ParticleSample& s = r.sample;
  const Lattice& lat = s.lattice;
  double lo[3], hi[3];
  domain(lat, lo, hi);
  std::ostringstream j;
  j << "{\n"
    << "  \"geo\": " << quoted(r.geo) << ",\n"
    << "  \"dimension\": " << r.dim << ",\n"
    << "  \"kernel\": " << quoted(r.kernel) << ",\n"
    << "  \"dp\": " << num(lat.dp) << ",\n"
    << "  \"h\": " << num(s.h) << ",\n"
    << "  \"wall_layers\": " << s.layers << ",\n"
    << "  \"domain\": {\"min\": " << vec(lo, r.dim) << ", \"max\": " << vec(hi, r.dim)
    << ", \"periodic\": " << list(periodic_axes(lat)) << "},\n"
    << "  \"model_box\": {\"min\": " << vec(r.model_min, r.dim) << ", \"max\": " << vec(r.model_max, r.dim) << "},\n"
    << "  \"lattice\": [" << lat.n[0] << ", " << lat.n[1] << (r.dim == 3 ? ", " + std::to_string(lat.n[2]) : "")
    << "],\n"
    << "  \"fluid\": {\"file\": \"fluid.vtu\", \"count\": " << s.fluid_count() << "},\n"
    << "  \"walls\": [";
  for (size_t g = 0; g < s.walls.size(); ++g)
    j << (g ? ", " : "") << "{\"name\": " << quoted(s.walls[g].name)
      << ", \"file\": " << quoted(wall_file_name(s.walls[g].name)) << ", \"group\": " << g
      << ", \"count\": " << s.walls[g].size() << "}";
  j << "],\n"
    << "  \"porosity\": {\"sampled\": " << num(s.porosity_sampled) << ", \"geometry\": " << num(s.porosity_geometry)
    << ", \"geometry_from\": " << quoted(r.fluid_measure_source) << "},\n"
    << "  \"mesh\": {\"size\": " << num(r.mesh_size) << ", \"cells\": " << r.cells
    << ", \"boundary_facets\": " << r.facets << ", \"cad_band\": " << num(s.cad_band)
    << ", \"cad_reclassified\": " << s.cad_reclassified << ", \"mesh_normals\": " << s.mesh_normals << "},\n";
  if (!r.foam_file.empty())
    j << "  \"openfoam\": {\"file\": " << quoted(r.foam_file) << ", \"patches\": " << list(r.foam.patches)
      << ", \"cells\": " << r.foam.cells << ", \"thickness\": " << num(r.foam.thickness) << "},\n";
  j << "  \"warnings\": " << list(r.warnings) << ",\n"
    << "  \"seconds\": {\"mesh\": " << num(r.seconds_mesh) << ", \"particles\": " << num(r.seconds_sample)
    << ", \"write\": " << num(r.seconds_write) << "}\n"
    << "}\n";
  return j.str();
}

std::string summary_text(const MeshReport& r, const std::filesystem::path& out_dir) {
  const ParticleSample& s = r.sample;
  const Lattice& lat = s.lattice;
  double lo[3], hi[3];
  domain(lat, lo, hi);
  std::ostringstream t;
  t.precision(6);
  t << "porosph-mesh: " << r.geo << " (" << r.dim << "D, " << r.kernel << "), dp = " << lat.dp << ", h = " << s.h
    << ", " << s.layers << " wall layers\n";
  t << "  mesh       " << r.cells << " fluid cells, " << r.facets << " boundary facets, size " << r.mesh_size << " ("
    << r.seconds_mesh << " s)\n";
  t << "  domain     min " << vec(lo, r.dim) << " max " << vec(hi, r.dim) << ", periodic "
    << (periodic_axes(lat).empty() ? "none" : list(periodic_axes(lat))) << ", lattice " << lat.n[0] << " x "
    << lat.n[1];
  if (r.dim == 3) t << " x " << lat.n[2];
  t << "\n  fluid      " << s.fluid_count() << " particles\n";
  t << "  walls      " << s.wall_count() << " particles:";
  for (const auto& w : s.walls) t << " " << w.name << " " << w.size();
  t << " (" << r.seconds_sample << " s)\n";
  const double diff = s.porosity_geometry > 0 ? 100 * (s.porosity_sampled / s.porosity_geometry - 1) : 0;
  t << "  porosity   sampled " << s.porosity_sampled << ", geometry " << s.porosity_geometry << " ("
    << r.fluid_measure_source << "), difference " << std::showpos << std::fixed << std::setprecision(2) << diff
    << std::noshowpos << " %\n";
  t.unsetf(std::ios::fixed);
  t << std::setprecision(6);
  t << "  wrote      ";
  for (size_t i = 0; i < r.files.size(); ++i) t << (i ? ", " : "") << (out_dir / r.files[i]).string();
  t << "\n";
  if (!r.foam_file.empty())
    t << "  OpenFOAM   gmshToFoam " << (out_dir / r.foam_file).string()
      << " -case CASE   (patches: " << list(r.foam.patches) << ")\n";
  for (const auto& w : r.warnings) t << "warning: " << w << "\n";
  return t.str();
}

}  // namespace porosph::meshing
