// porosph-mesh: .geo porous rocks -> SPH particle files (gmsh C++ API), and porous-rock generators.
//   porosph-mesh GEO -dp DP [-o DIR] [--layers N] [-setnumber NAME VALUE ...]
//   porosph-mesh generate array|random|graded ... -o ROCK.geo
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/exit_codes.hpp"
#include "axes_option.hpp"
#include "generate_commands.hpp"
#include "io/io_error.hpp"
#include "mesh_command.hpp"
#include "mesh_error.hpp"
#include "mesh_report.hpp"

#ifndef POROSPH_VERSION
#define POROSPH_VERSION "0.0.0"
#endif

namespace {

using namespace porosph;

// gmsh's own spellings (-dp, -setnumber) are accepted next to CLI11's --dp, --setnumber: CLI11 reads a
// single dash as a one-letter option.
std::vector<std::string> normalised_arguments(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-dp" || a == "-setnumber" || a == "-layers") a = "-" + a;
    args.push_back(a);
  }
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  return args;
}

int mesh_command(const meshing::MeshRunOptions& o, bool quiet) {
  try {
    const meshing::MeshReport r = meshing::run_mesh(o);
    if (!quiet) {
      std::fputs(meshing::summary_text(r, o.out_dir).c_str(), stdout);
    } else {
      for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    }
    return exit_code::ok;
  } catch (const meshing::MeshError& e) {
    std::fprintf(stderr, "porosph-mesh: %s\n", e.what());
    return exit_code::bad_case;
  } catch (const IoError& e) {
    std::fprintf(stderr, "porosph-mesh: I/O error: %s\n", e.what());
    return exit_code::io;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "porosph-mesh: internal error: %s\n", e.what());
    return exit_code::internal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "porosph-mesh: a gmsh .geo porous rock -> SPH particles (fluid.vtu, wall_<group>.vtu), a case snippet and an "
      "OpenFOAM mesh; or a generated rock (porosph-mesh generate ...)"};
  app.set_version_flag("--version", std::string("porosph-mesh ") + POROSPH_VERSION);

  meshing::MeshRunOptions opt;
  std::string geo, periodic, out_dir = ".";
  bool quiet = false, no_foam = false;
  app.add_option("GEO", geo, "the .geo file (Physical Surface/Volume \"fluid\" is the pore space)");
  app.add_option("--dp", opt.load.dp, "particle spacing (also -dp)");
  app.add_option("-o,--output", out_dir, "output directory (created if needed)")->capture_default_str();
  app.add_option("--layers", opt.sample.layers, "wall layers in dp (default: ceil(2h/dp), full kernel support)");
  app.add_option("--h-over-dp", opt.sample.h_over_dp, "smoothing length h / dp, as in the case")->capture_default_str();
  app.add_option("--mesh-size", opt.load.mesh_size, "largest gmsh element (default: dp in 2D, 2 dp in 3D)");
  app.add_option("--periodic", periodic, "treat these box sides as periodic (e.g. x,y) besides gmsh's Periodic ones");
  std::vector<std::string> set_numbers;  // NAME VALUE pairs, flattened
  app.add_option("--setnumber", set_numbers,
                 "set a .geo DefineConstant[] (or gmsh option): NAME VALUE (also -setnumber)")
      ->type_size(2)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_flag("--no-foam", no_foam, "do not write the OpenFOAM mesh (<geo stem>.msh)");
  app.add_option("--foam-thickness", opt.foam_thickness,
                 "2D: thickness of the extruded OpenFOAM mesh (default: mesh size)");
  app.add_flag("--verbose", opt.verbose, "show gmsh's messages");
  app.add_flag("--quiet", quiet, "print warnings and errors only");

  meshing::GenerateCommands generate(app);
  std::string command = "porosph-mesh";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  generate.set_command_line(command);

  try {
    app.parse(normalised_arguments(argc, argv));
    if (!generate.parsed()) {
      if (geo.empty()) throw CLI::RequiredError("GEO (or the generate command)");
      if (!(opt.load.dp > 0)) throw CLI::RequiredError("--dp (> 0)");
      meshing::parse_axes(periodic, 3, opt.load.periodic);
      for (size_t i = 0; i + 1 < set_numbers.size(); i += 2) {
        size_t used = 0;
        double v = 0;
        try {
          v = std::stod(set_numbers[i + 1], &used);
        } catch (const std::exception&) {
        }
        if (used == 0 || used != set_numbers[i + 1].size())
          throw CLI::ValidationError("--setnumber", set_numbers[i] + ": '" + set_numbers[i + 1] + "' is not a number");
        opt.set_numbers.emplace_back(set_numbers[i], v);
      }
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_code::usage;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "porosph-mesh: --periodic %s\n", e.what());
    return exit_code::usage;
  }
  if (generate.parsed()) return generate.run();
  opt.load.geo = geo;
  opt.sample.dp = opt.load.dp;
  opt.out_dir = out_dir;
  opt.foam = !no_foam;
  return mesh_command(opt, quiet);
}
