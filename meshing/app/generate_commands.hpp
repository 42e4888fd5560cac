#pragma once
// `porosph-mesh generate array|random|graded ...`: porous-rock generators writing .geo files.
#include <CLI/CLI.hpp>

namespace porosph::meshing {

class GenerateCommands {
 public:
  explicit GenerateCommands(CLI::App& parent);
  bool parsed() const;
  int run() const;                                               // exit code
  void set_command_line(const std::string& c) { command_ = c; }  // written into the .geo header

 private:
  CLI::App* generate_ = nullptr;
  CLI::App *array_ = nullptr, *random_ = nullptr, *graded_ = nullptr;
  // array
  std::string lattice_ = "square";
  double solid_fraction_ = 0, cell_ = 0;
  std::vector<int> cells_;
  // random and graded
  int dim_ = 2;
  std::vector<double> size_, radius_;
  double porosity_ = 0, min_gap_ = 0, throat_ = 0, dp_ = 0;
  uint64_t seed_ = 1;
  int attempts_ = 2000;
  std::string axis_ = "x";
  double from_ = 0, to_ = 0;
  int bins_ = 10;
  // all
  std::string periodic_;
  double mesh_size_ = 0;
  std::string output_;
  std::string command_;
  bool quiet_ = false;

  void add_random_options(CLI::App* c);
  void add_common_options(CLI::App* c, const std::string& periodic_default);
};

}  // namespace porosph::meshing
