#include "sph_to_foam.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "case/case_config.hpp"
#include "field_recipes.hpp"
#include "foam_fields.hpp"
#include "mesh_geometry.hpp"
#include "shepard.hpp"
#include "sph_frame.hpp"
#include "staged_directory.hpp"

namespace porosph::foam {

namespace {

std::vector<double> column(const VtuData& d, const char* name, double fallback) {
  const VtuArray* a = d.find(name);
  if (!a) return std::vector<double>(d.size(), fallback);
  if (a->components != 1) throw InputError(std::string("point array '") + name + "' must have one component");
  return a->as_double();
}

// Spacing of a lattice particle from its volume, the median over the particles (robust to the few
// compressed or stretched ones).
double spacing_from_volumes(const std::vector<double>& volumes, int dim) {
  std::vector<double> s;
  s.reserve(volumes.size());
  for (const double v : volumes)
    if (v > 0) s.push_back(std::pow(v, 1.0 / dim));
  if (s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

// The particles one interpolation uses, with their positions and volumes.
struct Cloud {
  std::vector<size_t> index;  // into the VTU
  std::vector<Vec3> points;
  std::vector<double> volumes;
};

Cloud select(const VtuData& d, const std::vector<double>& kind, const std::vector<double>& volume, bool walls) {
  Cloud c;
  for (size_t j = 0; j < d.size(); ++j)
    if (kind[j] == 0 || walls) {
      c.index.push_back(j);
      c.points.push_back({d.points[3 * j], d.points[3 * j + 1], d.points[3 * j + 2]});
      c.volumes.push_back(volume[j]);
    }
  return c;
}

// Per-particle values of one field, in the order of the cloud.
std::vector<double> particle_values(const FieldRecipe& r, const VtuData& d, const Cloud& c,
                                    const std::vector<double>& phase, double pressure_scale) {
  std::vector<double> src;
  if (r.source == FieldRecipe::Source::velocity) src = d.find("velocity")->as_double();
  if (r.source == FieldRecipe::Source::pressure) src = d.find("pressure")->as_double();
  if (r.source == FieldRecipe::Source::density) src = d.find("density")->as_double();
  if (r.source == FieldRecipe::Source::array) src = d.find(r.array)->as_double();
  std::vector<double> out(c.index.size() * r.components);
  for (size_t q = 0; q < c.index.size(); ++q)
    for (int k = 0; k < r.components; ++k) {
      const size_t j = c.index[q];
      double v = r.source == FieldRecipe::Source::phase_fraction ? (static_cast<int>(phase[j]) == r.phase ? 1.0 : 0.0)
                                                                 : src[j * r.components + k];
      if (r.source == FieldRecipe::Source::pressure) v *= pressure_scale;
      out[q * r.components + k] = v;
    }
  return out;
}

int dimension_of(const ConvertOptions& o, const std::optional<CaseConfig>& cfg, const VtuData& d) {
  if (o.dimension != 0) return o.dimension;
  if (cfg) return cfg->physics.dim;
  for (size_t j = 0; j < d.size(); ++j)
    if (d.points[3 * j + 2] != d.points[2]) return 3;
  return 2;  // every particle in one plane z = const
}

}  // namespace

ConvertReport sph_to_foam(const ConvertOptions& o) {
  ConvertReport rep;
  if (o.pressure != "kinematic" && o.pressure != "dynamic")
    throw InputError("--pressure must be kinematic or dynamic, not '" + o.pressure + "'");
  if (o.fallback != "nearest" && o.fallback != "zero")
    throw InputError("--fallback must be nearest or zero, not '" + o.fallback + "'");
  if (o.dimension != 0 && o.dimension != 2 && o.dimension != 3) throw InputError("--dimension must be 2 or 3");

  // Everything is read and checked before anything is written.
  const PolyMesh mesh = read_poly_mesh(o.foam_case);
  for (const Patch& p : mesh.patches)
    if (p.type == "processor" || p.type == "processorCyclic")
      throw InputError(mesh.dir.string() + ": a decomposed case (patch '" + p.name +
                       "'): run sphToFoam on the reconstructed case");
  const MeshGeometry geom = compute_geometry(mesh);
  const SphFrame frame = load_sph_frame(o.sph, o.time);
  const VtuData& d = frame.data;
  if (d.size() == 0) throw InputError(frame.file.string() + ": no particles");
  std::optional<CaseConfig> cfg;
  if (o.sph_case) cfg = read_case(*o.sph_case, o.sph_set);
  rep.dim = dimension_of(o, cfg, d);

  const std::vector<double> kind = column(d, "kind", 0), phase = column(d, "phase", 0);
  const std::vector<double> mass = column(d, "mass", 0), rho = column(d, "density", 0);
  const bool have_volumes = d.find("mass") && d.find("density");
  std::vector<double> volume(d.size(), 0.0);
  if (have_volumes)
    for (size_t j = 0; j < d.size(); ++j) volume[j] = rho[j] > 0 ? mass[j] / rho[j] : 0.0;

  // Smoothing length: given, or h_over_dp times the spacing (given, the case's, or the fluid volumes').
  std::vector<double> fluid_volumes;
  for (size_t j = 0; j < d.size(); ++j)
    if (kind[j] == 0) fluid_volumes.push_back(volume[j]);
  if (fluid_volumes.empty()) throw InputError(frame.file.string() + ": no fluid particles (kind 0)");
  rep.dp = o.dp;
  if (rep.dp == 0 && cfg) rep.dp = cfg->physics.dp;
  const double dp_volumes = have_volumes ? spacing_from_volumes(fluid_volumes, rep.dim) : 0;
  if (rep.dp == 0) rep.dp = dp_volumes;
  if (rep.dp > 0 && dp_volumes > 0 && std::fabs(dp_volumes / rep.dp - 1) > 0.05)
    rep.warnings.push_back("the particles' volumes give dp = " + format_number(dp_volumes) + ", not " +
                           format_number(rep.dp) + ": was the run made with other --set values?");
  double h_over_dp = o.h_over_dp;
  if (h_over_dp == 0 && cfg) h_over_dp = cfg->physics.h / cfg->physics.dp;
  if (h_over_dp == 0) h_over_dp = 2.0;
  rep.h = o.h > 0 ? o.h : h_over_dp * rep.dp;
  if (!(rep.h > 0))
    throw InputError(frame.file.string() + ": no mass/density arrays to infer the spacing from: give --h or --dp");
  if (!have_volumes) std::fill(volume.begin(), volume.end(), std::pow(rep.h / h_over_dp, rep.dim));

  ShepardSettings s;
  s.dim = rep.dim;
  s.h = rep.h;
  s.min_support = o.min_support;
  s.fallback = o.fallback == "zero" ? ShepardSettings::Fallback::zero : ShepardSettings::Fallback::nearest;
  if (cfg)
    for (int k = 0; k < 3; ++k) {
      s.periodic[k] = cfg->physics.periodic[k] && k < rep.dim;
      s.box_min[k] = cfg->physics.domain_min[k];
      s.box_max[k] = cfg->physics.domain_max[k];
      rep.periodic[k] = s.periodic[k];
    }
  // Phase fractions and species come from the fluid alone; U, p and rho also from the walls (their
  // velocity is the wall's, their pressure the one extrapolated to them), which keeps the no-slip
  // value in the sums next to a wall instead of a one-sided fluid average.
  const Cloud fluid = select(d, kind, volume, false);
  const ShepardInterpolator fluid_interp(fluid.points, fluid.volumes, geom.cell_centres, s);
  const bool any_wall = fluid.index.size() < d.size();
  const Cloud flow = o.include_walls && any_wall ? select(d, kind, volume, true) : Cloud{};
  std::unique_ptr<ShepardInterpolator> flow_interp;
  if (!flow.index.empty())
    flow_interp = std::make_unique<ShepardInterpolator>(flow.points, flow.volumes, geom.cell_centres, s);

  std::vector<std::string> phases = o.phase_names;
  if (phases.empty() && cfg)
    for (const auto& ph : cfg->physics.phases) phases.push_back(ph.name);
  int max_phase = 0;
  for (const size_t j : fluid.index) max_phase = std::max(max_phase, static_cast<int>(phase[j]));
  for (int k = static_cast<int>(phases.size()); k <= max_phase; ++k) phases.push_back("phase" + std::to_string(k));
  rep.rho_ref = o.rho_ref;
  if (rep.rho_ref == 0 && cfg && !cfg->physics.phases.empty()) rep.rho_ref = cfg->physics.phases[0].rho0;
  if (rep.rho_ref == 0) {
    double sum = 0;
    for (const size_t j : fluid.index) sum += rho[j];
    rep.rho_ref = sum / static_cast<double>(fluid.index.size());
  }
  const bool kinematic = o.pressure == "kinematic";
  rep.pressure = kinematic ? "kinematic p/rho_ref [m^2/s^2], rho_ref = " + format_number(rep.rho_ref) + " kg/m^3"
                           : "dynamic p [Pa]";

  std::vector<CellField> fields;
  for (const FieldRecipe& r : resolve_fields(o.fields, d, phases, kinematic, rep.warnings)) {
    CellField f{r.name, r.components, r.dimensions, r.note, {}};
    const bool flow_field = r.source == FieldRecipe::Source::velocity || r.source == FieldRecipe::Source::pressure ||
                            r.source == FieldRecipe::Source::density;
    const bool from_flow = flow_field && flow_interp;
    if (r.source == FieldRecipe::Source::support) {
      f.values = fluid_interp.support();
    } else if (r.source == FieldRecipe::Source::centres) {
      for (const Vec3& c : geom.cell_centres) f.values.insert(f.values.end(), c.begin(), c.end());
    } else {
      const Cloud& c = from_flow ? flow : fluid;
      const auto values = particle_values(r, d, c, phase, kinematic ? 1.0 / rep.rho_ref : 1.0);
      f.values = from_flow ? flow_interp->apply(values, r.components) : fluid_interp.apply(values, r.components);
      f.note += from_flow ? "; from fluid and wall particles" : "; from fluid particles";
    }
    fields.push_back(std::move(f));
    rep.fields.push_back(r.name);
  }

  rep.sph_file = frame.file;
  rep.time = frame.time;
  rep.cells = mesh.n_cells;
  rep.particles = fluid.index.size();
  rep.wall_particles = flow_interp ? flow.index.size() - fluid.index.size() : 0;
  rep.fallback_cells = fluid_interp.fallback_count();
  rep.fallback_cells_flow = flow_interp ? flow_interp->fallback_count() : rep.fallback_cells;
  const auto& sup = fluid_interp.support();
  rep.min_support = *std::min_element(sup.begin(), sup.end());
  double sum = 0;
  for (const double v : sup) sum += v;
  rep.mean_support = sum / static_cast<double>(sup.size());
  if (2 * rep.fallback_cells > rep.cells)
    rep.warnings.push_back(
        "most cells have too little SPH support: do the mesh and the particles cover the same "
        "region, in the same units?");

  const std::string name = o.output.empty() ? time_name(frame.time) : o.output;
  rep.directory = o.foam_case / name;
  StagedDirectory out(rep.directory, o.overwrite);
  for (const CellField& f : fields) out.write(f.name, vol_field_text(f, mesh, name));
  out.write("uniform/time", uniform_time_text(frame.time, name, frame.index));
  out.publish();
  return rep;
}

}  // namespace porosph::foam
