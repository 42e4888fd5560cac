// porosph: command-line entry point.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "app/exit_codes.hpp"
#include "backends/backend.hpp"
#include "case/case_config.hpp"
#include "io/io_error.hpp"
#include "run/simulation.hpp"

#ifndef POROSPH_VERSION
#define POROSPH_VERSION "0.0.0"
#endif

namespace {

int run_command(const std::string& case_dir, const std::vector<std::string>& overrides,
                const porosph::RunOptions& opt) {
  using namespace porosph;
  try {
    const CaseConfig cfg = read_case(case_dir, overrides);
    run_case(cfg, opt);
    return exit_code::ok;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "porosph: error in case: %s\n", e.what());
    return exit_code::bad_case;
  } catch (const BackendUnavailable& e) {
    std::fprintf(stderr, "porosph: %s\n", e.what());
    return exit_code::no_device;
  } catch (const Interrupted& e) {
    std::fprintf(stderr, "\nporosph: %s\n", e.what());
    return 128 + e.signal();
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "\nporosph: simulation failed: %s\n", e.what());
    return exit_code::failed_run;
  } catch (const IoError& e) {
    std::fprintf(stderr, "porosph: I/O error: %s\n", e.what());
    return exit_code::io;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "porosph: error in case '%s': %s\n", case_dir.c_str(), e.what());
    return exit_code::bad_case;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "porosph: internal error: %s\n", e.what());
    return exit_code::internal;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PoroSPH: pore-scale multiphase flow and transport with smoothed particle hydrodynamics"};
  app.set_version_flag("--version", std::string("porosph ") + POROSPH_VERSION +
                                        (porosph::cuda_backend_compiled() ? " (cpu, cuda)" : " (cpu)"));
  app.require_subcommand(1);

  std::string case_dir;
  porosph::RunOptions opt;
  std::vector<std::string> overrides;
  auto* run = app.add_subcommand("run", "run a case directory (or a case.toml file)");
  run->add_option("CASE", case_dir, "case directory holding case.toml, or the file itself")->required();
  run->add_option("--device", opt.device,
                  "backend: cpu or cuda (default: the case's [case].device, else cpu); cpu-float runs the GPU's float "
                  "storage on the CPU, for testing")
      ->check(CLI::IsMember({"cpu", "cuda", "cpu-float"}));
  run->add_option("--threads", opt.threads, "CPU threads (default: the case's, else all cores)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--output", opt.output_dir, "output directory (default: the case's [output].directory)");
  run->add_option("--set", overrides, "override a case value: section.key=value (TOML), repeatable")
      ->type_size(1)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::string restart;
  auto* restart_opt = run->add_option("--restart", restart,
                                      "continue from a checkpoint (default: OUTPUT/checkpoint.bin; "
                                      "OUTPUT/checkpoint.prev.bin is the one before)")
                          ->expected(0, 1);
  run->add_flag("--quiet", opt.quiet, "print errors only");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return porosph::exit_code::usage;
  }
  if (run->parsed()) {
    if (restart_opt->count()) opt.restart = std::filesystem::path(restart);
    return run_command(case_dir, overrides, opt);
  }
  return porosph::exit_code::usage;
}
