// Times the steps of a case on one backend: particle-steps per second and milliseconds per step for each
// stage. Outputs are not written; the case is only read for its particles and physics.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "backends/backend.hpp"
#include "case/case_config.hpp"
#include "case/particle_builder.hpp"

int main(int argc, char** argv) {
  using namespace porosph;
  CLI::App app{"porosph-bench: particle-steps per second of a case"};
  std::string case_dir, device = "cpu";
  int threads = 0, steps = 200, warmup = 20, reach = 0;
  bool cell_by_cell = false, no_cull = false, generic_terms = false;
  std::vector<std::string> overrides;
  app.add_option("CASE", case_dir, "case directory or case.toml")->required();
  app.add_option("--device", device, "cpu or cuda")->check(CLI::IsMember({"cpu", "cuda", "cpu-float"}));
  app.add_option("--threads", threads, "CPU threads (0: all)");
  app.add_option("--steps", steps, "timed steps");
  app.add_option("--warmup", warmup, "untimed steps first");
  app.add_option("--reach", reach, "neighbour cells per support, 1, 2 or 3 (0: the backend's default)");
  app.add_flag("--cell-by-cell", cell_by_cell,
               "cuda, cpu-float: sweep the adjacent cells one by one instead of by rows (the same sums)");
  app.add_flag("--no-cull", no_cull,
               "sweep every adjacent cell, also those beyond a particle's search radius (the same sums)");
  app.add_flag("--generic-terms", generic_terms,
               "the fluid sweep that reads every term switch from the case, also where one is built for its terms "
               "(the same sums)");
  bool x_order_on = false, x_order_off = false;
  auto* on = app.add_flag("--x-order", x_order_on,
                          "cuda, cpu-float: order each cell's particles by x and stop each row walk past the "
                          "particle's reach (the same pairs; the CUDA backend's default in 3D)");
  app.add_flag("--no-x-order", x_order_off, "cuda, cpu-float: arrival order in each cell, rows swept whole")
      ->excludes(on);
  bool row_masks = false;
  app.add_flag("--row-masks", row_masks,
               "cuda, cpu-float: test each row's candidates 32 at a time into a bit mask before summing their pairs "
               "(the same sums)");
  app.add_option("--set", overrides, "override a case value (section.key=value)")
      ->type_size(1)
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  CLI11_PARSE(app, argc, argv);
  std::optional<bool> x_order;  // unset: the backend's default
  if (x_order_on || x_order_off) x_order = x_order_on;

  try {
    const CaseConfig cfg = read_case(case_dir, overrides);
    const ParticleSet ps = build_particles(cfg);
    auto backend = make_backend(cfg.physics, BackendOptions{device, threads, 0, reach, cell_by_cell, no_cull,
                                                            generic_terms, x_order, row_masks});
    backend->upload(ps);
    const PhysicsSetup& ph = cfg.physics;
    // a fixed step from the initial state keeps runs comparable
    const StepStats st0 = backend->stats();
    const double dt = cfg.time.dt_fixed > 0 ? cfg.time.dt_fixed
                                            : stable_timestep(cfg.time.limits, ph.h, ph.max_c0(), std::sqrt(st0.v_max2),
                                                              std::max(std::sqrt(st0.a_max2), 9.81), ph.max_nu());
    for (int i = 0; i < warmup; ++i) backend->step(dt);
    const uint64_t sorts0 = backend->sorts();
    const auto t0 = std::chrono::steady_clock::now();
    StepStats st;
    for (int i = 0; i < steps; ++i) st = backend->step(dt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const uint64_t sorts = backend->sorts() - sorts0;
    if (st.non_finite || st.lost) {
      std::fprintf(stderr, "porosph-bench: the case went wrong during the benchmark (NaN or lost particles)\n");
      return 4;
    }
    // second pass with stage timing (synchronising after each stage)
    backend->enable_timing(true);
    for (int i = 0; i < std::max(steps / 4, 10); ++i) backend->step(dt);
    const StageTimes times = backend->stage_times();

    const double n = static_cast<double>(ps.size());
    std::printf("case        %s (%dD)\nbackend     %s\n", cfg.name.c_str(), ph.dim, backend->description().c_str());
    std::printf("particles   %zu (%zu fluid, %zu wall)\n", ps.size(), ps.count(Kind::fluid), ps.count(Kind::wall));
    std::printf("steps       %d timed after %d warm-up, dt = %.4g s\n", steps, warmup, dt);
    std::printf("wall time   %.3f s, %.3f ms/step\n", wall, 1e3 * wall / steps);
    std::printf("throughput  %.4g particle-steps/s\n", n * steps / wall);
    std::printf("sorts       %llu cell sorts in the %d timed steps (skin %g of the support)\n",
                static_cast<unsigned long long>(sorts), steps, ph.skin);
    // exact (hexadecimal) extremes after the timed steps: two builds that must visit the same pairs in the
    // same order show the same digits
    std::printf("state       max |v|^2 %a, max |a|^2 %a, rho/rho0 %a .. %a\n", st.v_max2, st.a_max2, st.rho_min,
                st.rho_max);
    std::printf("memory      %.1f bytes/particle (%.3g GB held by the backend)\n", backend->memory_bytes() / n,
                backend->memory_bytes() / 1e9);
    std::printf("stages (ms/step, synchronised):");
    double total = 0;
    for (int s = 0; s < StageTimes::count; ++s) total += times.seconds[s];
    for (int s = 0; s < StageTimes::count; ++s)
      std::printf(" %s %.3f (%.0f%%)", StageTimes::name(s), 1e3 * times.seconds[s] / times.steps,
                  100 * times.seconds[s] / total);
    std::printf("\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "porosph-bench: %s\n", e.what());
    return 1;
  }
}
