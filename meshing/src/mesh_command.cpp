#include "mesh_command.hpp"

#include <chrono>
#include <set>

#include "cad_projector.hpp"
#include "geometry_checks.hpp"
#include "io/atomic_file.hpp"
#include "mesh_error.hpp"
#include "mesh_report.hpp"
#include "particle_files.hpp"
#include "staged_directory.hpp"

namespace porosph::meshing {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  write_file_atomically(p, [&](std::string& b) { b = text; });
}
}  // namespace

MeshReport run_mesh(const MeshRunOptions& o) {
  MeshReport r;
  r.geo = o.load.geo.string();
  if (!(o.load.dp > 0)) throw MeshError("dp must be > 0 (got " + std::to_string(o.load.dp) + ")");
  if (!(o.sample.h_over_dp >= 0.5 && o.sample.h_over_dp <= 4))
    throw MeshError("h/dp must lie in [0.5, 4], as in a case file");
  if (o.sample.layers < 0) throw MeshError("--layers must be >= 0 (0: enough for full kernel support)");

  GmshSession gmsh(o.set_numbers, o.verbose);
  auto t0 = std::chrono::steady_clock::now();
  const MeshedModel model = load_geo(o.load, gmsh, r.warnings);
  r.seconds_mesh = seconds_since(t0);
  r.kernel = model.kernel;
  r.dim = model.dim;
  r.cells = model.fluid.size();
  r.facets = model.facet_count();
  r.mesh_size = model.mesh_size;
  r.fluid_measure_source = model.fluid_measure_source;
  for (int d = 0; d < 3; ++d) {
    r.model_min[d] = model.box_min[d];
    r.model_max[d] = model.box_max[d];
  }

  t0 = std::chrono::steady_clock::now();
  CadProjector cad(model);
  SampleOptions so = o.sample;
  so.dp = o.load.dp;
  r.sample = sample_particles(model, &cad, so, r.geo);
  for (auto& w : check_geometry(model, r.sample, r.geo)) r.warnings.push_back(std::move(w));
  r.sample.inside.clear();
  r.sample.inside.shrink_to_fit();
  r.seconds_sample = seconds_since(t0);

  std::set<std::string> names;
  for (const auto& w : r.sample.walls)
    if (!names.insert(wall_file_name(w.name)).second)
      throw MeshError(r.geo + ": two wall groups map to the same file name " + wall_file_name(w.name) +
                      "; rename one of them");

  t0 = std::chrono::steady_clock::now();
  StagedDirectory out(o.out_dir);
  r.files = write_particle_files(r.sample, out);
  if (o.foam) {
    r.foam_file = o.load.geo.stem().string() + ".msh";
    const double thickness = o.foam_thickness > 0 ? o.foam_thickness : model.mesh_size;
    write_text(out.file(r.foam_file), foam_msh_text(model, thickness, r.foam));
    r.files.push_back(r.foam_file);
  }
  r.files.push_back("case-snippet.toml");
  r.files.push_back("summary.json");
  r.seconds_write = seconds_since(t0);
  write_text(out.file("case-snippet.toml"), case_snippet(r));
  write_text(out.file("summary.json"), summary_json(r));
  out.commit();
  return r;
}

}  // namespace porosph::meshing
