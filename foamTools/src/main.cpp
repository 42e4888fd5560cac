// sphToFoam: an SPH output time -> OpenFOAM fields on a polyMesh (see foamTools/README.md).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/exit_codes.hpp"
#include "case/case_config.hpp"
#include "io/io_error.hpp"
#include "sph_to_foam.hpp"

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

void print_report(const porosph::foam::ConvertReport& r) {
  const char* axes = "xyz";
  std::string periodic;
  for (int k = 0; k < 3; ++k)
    if (r.periodic[k]) periodic += axes[k];
  std::printf("sphToFoam: %s (t = %g) -> %s\n", r.sph_file.c_str(), r.time, r.directory.c_str());
  std::printf("  %zu cells from %zu particles, %dD, h = %g (dp = %g), periodic: %s\n", r.cells, r.particles, r.dim, r.h,
              r.dp, periodic.empty() ? "none" : periodic.c_str());
  std::printf("  fields: %s; p is %s\n", join(r.fields).c_str(), r.pressure.c_str());
  std::printf(
      "  fluid support sum V W: min %.3g, mean %.3g; cells below the threshold, given the fallback value: %zu "
      "(%zu for U, p, rho)\n",
      r.min_support, r.mean_support, r.fallback_cells, r.fallback_cells_flow);
  for (const auto& w : r.warnings) std::fprintf(stderr, "sphToFoam: warning: %s\n", w.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace porosph;
  CLI::App app{
      "sphToFoam: interpolates one SPH output time onto the cell centres of an OpenFOAM mesh (Shepard-normalised "
      "Wendland C2 sums) and writes it as an OpenFOAM time directory"};
  foam::ConvertOptions o;
  double time = 0;
  std::string fields, phases;
  std::string sph_case;
  app.add_option("SPH", o.sph, "an SPH output: particles_NNNN.vtu, series.pvd, or the output directory")->required();
  app.add_option("CASE", o.foam_case, "OpenFOAM case directory (constant/polyMesh in ASCII)")->required();
  auto* t = app.add_option("--time", time, "SPH output time to convert (default: the latest in series.pvd)");
  app.add_option("--output", o.output, "time directory to write (default: the time, as OpenFOAM names it)");
  app.add_option(
      "--fields", fields,
      "comma-separated: U, p, rho, alpha, alpha.<phase>, sphSupport, sphCellCentres, a species name, NAME=ARRAY "
      "(default: U,p,rho,alpha and every species array)");
  app.add_option("--sph-case", sph_case,
                 "the SPH case (directory or case.toml): dimension, dp, h, periodicity, phases");
  app.add_option("--sph-set", o.sph_set, "a --set override that SPH run used (repeatable)")
      ->type_size(1)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--h", o.h, "smoothing length (default: h_over_dp * dp)")->check(CLI::PositiveNumber);
  app.add_option("--dp", o.dp, "particle spacing (default: the case's, else from the particle volumes m/rho)")
      ->check(CLI::PositiveNumber);
  app.add_option("--h-over-dp", o.h_over_dp, "h/dp when h is not given (default: the case's, else 2)")
      ->check(CLI::PositiveNumber);
  app.add_option("--dimension", o.dimension, "2 or 3 (default: the case's, else 2 when all particles share one z)")
      ->check(CLI::IsMember({2, 3}));
  app.add_option("--phases", phases, "comma-separated phase names, by phase index (default: the case's)");
  app.add_option("--pressure", o.pressure, "units of p: kinematic (p/rho_ref, m^2/s^2; default) or dynamic (Pa)")
      ->check(CLI::IsMember({"kinematic", "dynamic"}));
  app.add_option("--rho-ref", o.rho_ref,
                 "reference density of the kinematic pressure (default: the first phase's "
                 "rho0, else the mean fluid density)")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-support", o.min_support,
                 "cells whose support sum V W is below this take the fallback value (default 0.1)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--fallback", o.fallback, "value of cells with too little support: nearest (particle) or zero")
      ->check(CLI::IsMember({"nearest", "zero"}));
  bool fluid_only = false;
  app.add_flag("--fluid-only", fluid_only,
               "interpolate U, p, rho from fluid particles only (default: walls too; alpha and species always fluid)");
  app.add_flag("--overwrite", o.overwrite, "replace an existing time directory");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? exit_code::ok : exit_code::usage;
  }
  if (t->count()) o.time = time;
  o.include_walls = !fluid_only;
  if (!sph_case.empty()) o.sph_case = sph_case;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    size_t at = 0;
    while (at <= s.size() && !s.empty()) {
      const size_t comma = s.find(',', at);
      const std::string item = s.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      if (!item.empty()) out.push_back(item);
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    return out;
  };
  o.fields = split(fields);
  o.phase_names = split(phases);

  try {
    print_report(foam::sph_to_foam(o));
    return exit_code::ok;
  } catch (const IoError& e) {
    std::fprintf(stderr, "sphToFoam: %s\n", e.what());
    return exit_code::io;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "sphToFoam: error in the SPH case: %s\n", e.what());
    return exit_code::bad_case;
  } catch (const foam::InputError& e) {
    std::fprintf(stderr, "sphToFoam: %s\n", e.what());
    return exit_code::bad_case;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphToFoam: internal error: %s\n", e.what());
    return exit_code::internal;
  }
}
