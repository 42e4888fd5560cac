#include "generate_commands.hpp"

#include <cmath>
#include <cstdio>

#include "app/exit_codes.hpp"
#include "axes_option.hpp"
#include "generators/geo_writer.hpp"
#include "generators/grain_arrays.hpp"
#include "generators/grain_pack.hpp"
#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph::meshing {

GenerateCommands::GenerateCommands(CLI::App& parent) {
  generate_ =
      parent.add_subcommand("generate", "write a porous-rock .geo (OpenCASCADE): regular array, random or graded pack");
  generate_->require_subcommand(1);

  array_ = generate_->add_subcommand("array", "regular array of discs or spheres (periodic unit cell or N cells)");
  array_->add_option("--lattice", lattice_, "square, hexagonal (2D discs); sc, bcc, fcc (3D spheres)")
      ->capture_default_str();
  array_->add_option("--solid-fraction", solid_fraction_, "grain area (volume) / cell area (volume)")->required();
  array_->add_option("--cell", cell_, "cell side l (the hexagonal cell is l x sqrt(3) l)")->required();
  array_->add_option("--cells", cells_, "cells along x, y[, z] (default 1 each: the unit cell)")->expected(2, 3);
  array_->add_option("--dp", dp_, "particle spacing: the box is made a whole number of dp (hexagonal: stretched)");
  add_common_options(array_, "all");

  random_ = generate_->add_subcommand("random", "random non-overlapping polydisperse grains at a target porosity");
  add_random_options(random_);
  random_->add_option("--porosity", porosity_, "target porosity (fluid / box)")->required();
  add_common_options(random_, "none");

  graded_ = generate_->add_subcommand("graded", "random grains with porosity varying linearly along an axis");
  add_random_options(graded_);
  graded_->add_option("--axis", axis_, "axis along which the porosity varies")
      ->check(CLI::IsMember({"x", "y", "z"}))
      ->capture_default_str();
  graded_->add_option("--porosity-from", from_, "porosity at the low end of the axis")->required();
  graded_->add_option("--porosity-to", to_, "porosity at the high end of the axis")->required();
  graded_->add_option("--bins", bins_, "slabs across the axis, each filled to its own porosity")->capture_default_str();
  add_common_options(graded_, "none");
}

void GenerateCommands::add_random_options(CLI::App* c) {
  c->add_option("--dim", dim_, "2 (discs) or 3 (spheres)")->check(CLI::IsMember({2, 3}))->capture_default_str();
  c->add_option("--size", size_, "box size along x, y[, z]; the box starts at the origin")->required()->expected(2, 3);
  c->add_option("--radius", radius_, "grain radius, or a range RMIN RMAX (uniform)")->required()->expected(1, 2);
  c->add_option("--min-gap", min_gap_, "smallest fluid gap between grains (and to non-periodic sides)");
  c->add_option("--throat", throat_, "smallest gap in particle spacings: --min-gap = THROAT * DP (needs --dp)");
  c->add_option("--dp", dp_, "particle spacing the rock is meant for (with --throat)");
  c->add_option("--seed", seed_, "random seed: the same seed gives the same rock")->capture_default_str();
  c->add_option("--attempts", attempts_,
                "random free positions tried per grain before it is placed overlapping and pushed free")
      ->capture_default_str();
}

void GenerateCommands::add_common_options(CLI::App* c, const std::string& periodic_default) {
  c->add_option("--periodic", periodic_,
                "periodic axes: e.g. x,y, or all, or none (default: " + periodic_default + ")");
  c->add_option("--mesh-size", mesh_size_, "mesh size written into the .geo (DefineConstant lc)");
  c->add_option("-o,--output", output_, "the .geo file to write")->required();
  c->add_flag("--quiet", quiet_, "print errors only");
}

bool GenerateCommands::parsed() const { return generate_->parsed(); }

int GenerateCommands::run() const {
  using namespace gen;
  try {
    Pack pack;
    const int dim = array_->parsed() ? array_dimension(parse_array_lattice(lattice_)) : dim_;
    bool periodic[3];
    const std::string axes = periodic_.empty() ? (array_->parsed() ? "all" : "none") : periodic_;
    parse_axes(axes == "all" ? std::string("xyz").substr(0, dim) : axes, dim, periodic);
    if (array_->parsed()) {
      ArrayOptions o;
      o.lattice = parse_array_lattice(lattice_);
      o.solid_fraction = solid_fraction_;
      o.cell = cell_;
      o.dp = dp_;
      if (!cells_.empty() && static_cast<int>(cells_.size()) != dim)
        throw GeneratorError("--cells needs " + std::to_string(dim) + " numbers for a " + std::to_string(dim) +
                             "D array");
      for (size_t d = 0; d < cells_.size(); ++d) o.cells[d] = cells_[d];
      for (int d = 0; d < 3; ++d) o.periodic[d] = periodic[d];
      pack = regular_array(o);
    } else {
      RandomPackOptions o;
      o.dim = dim_;
      if (static_cast<int>(size_.size()) != dim_)
        throw GeneratorError("--size needs " + std::to_string(dim_) + " numbers for --dim " + std::to_string(dim_));
      for (int d = 0; d < dim_; ++d) o.size[d] = size_[d];
      for (int d = 0; d < 3; ++d) o.periodic[d] = periodic[d];
      o.r_min = radius_.front();
      o.r_max = radius_.back();
      if (throat_ > 0 && min_gap_ > 0) throw GeneratorError("give --min-gap or --throat with --dp, not both");
      if (throat_ > 0 && !(dp_ > 0)) throw GeneratorError("--throat counts particle spacings: give --dp too");
      o.min_gap = throat_ > 0 ? throat_ * dp_ : min_gap_;
      o.seed = seed_;
      o.attempts = attempts_;
      if (random_->parsed()) {
        o.porosity = porosity_;
        pack = random_pack(o);
      } else {
        GradedPackOptions g;
        g.base = o;
        g.axis = axis_[0] - 'x';
        g.porosity_from = from_;
        g.porosity_to = to_;
        g.bins = bins_;
        pack = graded_pack(g);
      }
    }
    GeoOptions go;
    go.command = command_;
    go.mesh_size = mesh_size_;
    const std::string text = geo_text(pack, go);
    write_file_atomically(output_, [&](std::string& b) { b = text; });
    if (!quiet_) {
      std::printf("porosph-mesh generate: wrote %s\n", output_.c_str());
      for (const auto& line : pack.description) std::printf("  %s\n", line.c_str());
    }
    return exit_code::ok;
  } catch (const GeneratorError& e) {
    std::fprintf(stderr, "porosph-mesh generate: %s\n", e.what());
    return exit_code::bad_case;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "porosph-mesh generate: --periodic %s\n", e.what());
    return exit_code::usage;
  } catch (const IoError& e) {
    std::fprintf(stderr, "porosph-mesh generate: I/O error: %s\n", e.what());
    return exit_code::io;
  }
}

}  // namespace porosph::meshing
