#include "run/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "backends/backend.hpp"
#include "case/particle_builder.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/history.hpp"
#include "io/io_error.hpp"
#include "io/line_probe.hpp"
#include "io/particle_io.hpp"
#include "io/pvd.hpp"
#include "run/async_output.hpp"
#include "run/progress.hpp"
#include "run/signals.hpp"

namespace porosph {

namespace {

// Weak compressibility holds density variations near 1 % (c0 about 10x the largest speed, Monaghan
// 1994); five times that in any fluid particle means the sound speed is too low for the flow, and the
// results are those of a compressible fluid. A warning, once per run: the run goes on (the density band
// stops a blow-up).
constexpr double kCompressibilityWarning = 0.05;

std::vector<double> output_schedule(const TimeControl& tc) {
  std::set<double> t{0.0, tc.end};
  if (tc.output_interval > 0)
    for (int64_t k = 1;; ++k) {
      const double x = k * tc.output_interval;
      if (x >= tc.end * (1 - 1e-12)) break;
      t.insert(x);
    }
  for (double x : tc.output_times) t.insert(x);
  // merge instants closer than rounding
  std::vector<double> out;
  for (double x : t)
    if (out.empty() || x - out.back() > 1e-12 * std::max(1.0, std::abs(x))) out.push_back(x);
  return out;
}

std::string describe_bad_particle(const ParticleSet& ps, uint32_t id) {
  if (id >= ps.size()) return "";
  char buf[256];
  std::snprintf(
      buf, sizeof buf, " (particle id %u at x = %.6g, y = %.6g, z = %.6g, |v| = %.4g, rho = %.6g)", id, ps.pos[0][id],
      ps.pos[1][id], ps.pos[2][id],
      std::sqrt(ps.vel[0][id] * ps.vel[0][id] + ps.vel[1][id] * ps.vel[1][id] + ps.vel[2][id] * ps.vel[2][id]),
      ps.rho[id]);
  return buf;
}

// Upper bounds of the concentrations for the reaction time-step limit: a species that no reaction
// produces never exceeds its initial maximum (diffusion obeys a maximum principle and reactions only
// consume it); one that is produced is bounded here by the largest initial total of all species.
std::vector<double> concentration_bounds(const ParticleSet& ps, const TransportSetup& tr) {
  const size_t ns = tr.species.size();
  std::vector<double> cmax(ns, 0.0);
  double total_max = 0;
  for (size_t i = 0; i < ps.size(); ++i) {
    double total = 0;
    for (size_t k = 0; k < ns; ++k) {
      cmax[k] = std::max(cmax[k], ps.conc[k][i]);
      total += ps.conc[k][i];
    }
    total_max = std::max(total_max, total);
  }
  for (const auto& r : tr.all_reactions())
    for (int p : r.products) cmax[p] = total_max;
  return cmax;
}

}  // namespace

RunSummary run_case(const CaseConfig& cfg, const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  const PhysicsSetup& phys = cfg.physics;

  ParticleSet ps = build_particles(cfg);
  BackendOptions bo;
  bo.device = opt.device.empty() ? cfg.device : opt.device;
  bo.threads = opt.threads >= 0 ? opt.threads : cfg.threads;
  std::unique_ptr<Backend> backend = make_backend(phys, bo);

  RunSummary sum;
  sum.output_dir = opt.output_dir.empty() ? cfg.output_dir : opt.output_dir;
  sum.particles = ps.size();
  sum.fluid = ps.count(Kind::fluid);
  sum.wall = ps.count(Kind::wall);
  ensure_writable_directory(sum.output_dir);

  if (!opt.quiet)
    std::fprintf(stderr,
                 "porosph: case '%s' (%dD): %zu particles (%zu fluid, %zu wall), dp = %g, h = %g\n"
                 "porosph: backend %s; output in %s\n",
                 cfg.name.c_str(), phys.dim, sum.particles, sum.fluid, sum.wall, phys.dp, phys.h,
                 backend->description().c_str(), sum.output_dir.string().c_str());

  // A restart continues the run a checkpoint froze: same particle order, time, outputs and history.
  Checkpoint restart;
  if (opt.restart) {
    const auto file = opt.restart->empty() ? checkpoint_path(sum.output_dir) : *opt.restart;
    restart = read_checkpoint(file);
    if (restart.state.n != ps.size())
      throw CaseError(file.string() + ": the checkpoint holds " + std::to_string(restart.state.n) +
                      " particles but case '" + cfg.name + "' makes " + std::to_string(ps.size()));
    try {
      backend->restore_state(restart.state);
    } catch (const std::invalid_argument& e) {
      throw CaseError(file.string() + ": " + e.what());
    }
    if (!opt.quiet)
      std::fprintf(stderr, "porosph: restarting from %s at t = %.9g, step %llu\n", file.string().c_str(),
                   restart.run.time, static_cast<unsigned long long>(restart.run.step));
  } else {
    backend->upload(ps);
  }

  PvdSeries pvd(sum.output_dir / "series.pvd");
  if (opt.restart) pvd.restore(restart.run.outputs);
  std::vector<std::string> cols{"time", "step", "dt", "kinetic_energy"};
  for (const auto& p : phys.phases) cols.push_back("mass_" + p.name);
  for (int d = 0; d < phys.dim; ++d) cols.push_back(std::string("momentum_") + "xyz"[d]);
  for (const auto& sp : phys.transport.species) cols.push_back("species_" + sp.name);
  HistoryWriter history(sum.output_dir / "history.csv", cols, opt.restart ? restart.run.step : HistoryWriter::kFresh);
  // A restart keeps the rows of the outputs written before its checkpoint.
  std::vector<std::unique_ptr<LineProbeWriter>> lines;
  for (const auto& lp : cfg.lines)
    lines.push_back(std::make_unique<LineProbeWriter>(sum.output_dir / ("line_" + lp.name + ".csv"), lp, phys,
                                                      opt.restart ? restart.run.next_out : LineProbeWriter::kFresh));

  const std::vector<double> schedule = output_schedule(cfg.time);
  size_t next_out = opt.restart ? restart.run.next_out : 0;
  int frame = opt.restart ? restart.run.frame : 0;
  AsyncOutput writer;
  ParticleSet snapshot;
  // The state is copied off the backend here; encoding and writing happen while the next steps run.
  auto write_output = [&](double t) {
    writer.wait();
    backend->download(snapshot);
    char name[64];
    std::snprintf(name, sizeof name, "particles_%04d.vtu", frame++);
    writer.submit([&, t, file = std::string(name)] {
      write_vtu(sum.output_dir / file, particles_to_vtu(snapshot, phys));
      pvd.add(t, file);
      for (auto& l : lines) l->write(snapshot, t);
    });
  };
  const size_t n_species = phys.transport.species.size();
  // Returns false when a species total is not finite (the concentrations blew up).
  auto write_history = [&](double t, uint64_t step, double dt) {
    const Totals tot = backend->totals();
    std::vector<double> row{t, static_cast<double>(step), dt, tot.kinetic};
    for (size_t p = 0; p < phys.phases.size(); ++p) row.push_back(tot.mass[p]);
    for (int d = 0; d < phys.dim; ++d) row.push_back(tot.momentum[d]);
    bool finite = true;
    if (n_species) {
      const SpeciesTotals sp = backend->species_totals();
      for (size_t k = 0; k < n_species; ++k) {
        row.push_back(sp.amount[k]);
        finite = finite && std::isfinite(sp.amount[k]);
      }
    }
    history.write(row);
    return finite;
  };
  auto fail = [&](const std::string& what, double t, uint64_t step, uint32_t bad_id) {
    // Keep what is written; add the state at failure for inspection.
    std::string where;
    try {
      writer.wait();
      backend->download(ps);
      where = describe_bad_particle(ps, bad_id);
      write_vtu(sum.output_dir / "failure.vtu", particles_to_vtu(ps, phys));
    } catch (const std::exception&) {
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, " at step %llu, t = %.9g", static_cast<unsigned long long>(step), t);
    throw SimulationError(what + buf + where + "; state written to " + (sum.output_dir / "failure.vtu").string());
  };

  double t = opt.restart ? restart.run.time : 0.0;
  uint64_t step = opt.restart ? restart.run.step : 0;
  double dt_first = opt.restart ? restart.run.dt_first : 0.0;
  StepStats st = backend->stats();
  if (st.non_finite) fail("the initial state holds NaN or Inf", t, step, st.first_bad_id);
  if (st.lost) fail(std::to_string(st.lost) + " particles lie outside the domain", t, step, st.first_bad_id);
  if (!opt.restart) {
    if (next_out < schedule.size() && schedule[next_out] <= 0) {
      write_output(0.0);
      ++next_out;
    }
    write_history(0.0, 0, 0.0);
  }

  // Checkpoints: every checkpoint_interval of simulated time and checkpoint_wall_interval of wall time,
  // on SIGINT/SIGTERM (then the run stops), and at the end.
  uint64_t checkpointed_step = opt.restart ? step : ~uint64_t(0);
  auto checkpoint = [&] {
    if (checkpointed_step == step) return;
    checkpointed_step = step;
    writer.wait();  // the .pvd entries it lists must be on disk
    Checkpoint c;
    c.case_name = cfg.name;
    c.device = backend->description();
    c.run = RunState{t, step, frame, static_cast<uint32_t>(next_out), dt_first, pvd.entries()};
    c.state = backend->save_state();
    write_checkpoint(sum.output_dir, c);
  };
  const double ck_sim = cfg.checkpoint_interval, ck_wall = cfg.checkpoint_wall_interval;
  double next_ck_sim = ck_sim > 0 ? (std::floor(t / ck_sim + 1e-9) + 1) * ck_sim : 1e300;
  auto last_ck_wall = Clock::now();
  StopSignals stop_signals;

  const double h = phys.h_min(), c_max = phys.max_c0(), nu_max = phys.laminar ? phys.max_nu() : 0.0;
  const double D_max = phys.transport.max_D();
  const double rate_max = phys.transport.rate_bound(concentration_bounds(ps, phys.transport));
  Progress progress(cfg.time.end, opt.quiet);
  bool warned_compressible = false;
  while (next_out < schedule.size()) {
    double dt = cfg.time.dt_fixed > 0 ? cfg.time.dt_fixed
                                      : stable_timestep(cfg.time.limits, h, c_max, std::sqrt(st.v_max2),
                                                        std::sqrt(st.a_max2), nu_max, D_max, rate_max);
    if (!(dt > 0) || !std::isfinite(dt)) fail("the time step is not a positive number", t, step, st.first_bad_id);
    if (dt_first == 0) dt_first = dt;
    if (dt < 1e-6 * dt_first) fail("the time step collapsed (dt = " + std::to_string(dt) + ")", t, step, 0xFFFFFFFFu);
    // Land exactly on output times, and avoid a sliver of a step just before one.
    const double target = schedule[next_out];
    bool hit = false;
    if (t + dt >= target * (1 - 1e-12) - 1e-300) {
      dt = target - t;
      hit = true;
    } else if (t + 1.5 * dt > target) {
      dt = 0.5 * (target - t);
    }
    st = backend->step(dt);
    t = hit ? target : t + dt;
    ++step;
    if (st.non_finite)
      fail("the solution became NaN or Inf (blow-up; try a smaller dt or cfl)", t, step, st.first_bad_id);
    if (st.lost) fail(std::to_string(st.lost) + " particles left the domain", t, step, st.first_bad_id);
    if (!warned_compressible && std::max(1 - st.rho_min, st.rho_max - 1) > kCompressibilityWarning) {
      warned_compressible = true;
      const bool low = 1 - st.rho_min > st.rho_max - 1;
      progress.finish();  // the warning on a line of its own
      std::fprintf(stderr,
                   "porosph: warning: case '%s': rho/rho0 = %.4g at step %llu, t = %.6g (particle id %u): weakly "
                   "compressible SPH keeps densities within about 1 %% of rho0; raise the phases' c0 (about 10x "
                   "the largest speed). Not repeated.\n",
                   cfg.name.c_str(), low ? st.rho_min : st.rho_max, static_cast<unsigned long long>(step), t,
                   low ? st.rho_min_id : st.rho_max_id);
    }
    if (st.rho_min < cfg.time.density_band[0] || st.rho_max > cfg.time.density_band[1]) {
      const bool low = st.rho_min < cfg.time.density_band[0];
      char what[160];
      std::snprintf(what, sizeof what, "density left the band [%g, %g] rho0 (rho/rho0 = %.6g)",
                    cfg.time.density_band[0], cfg.time.density_band[1], low ? st.rho_min : st.rho_max);
      fail(what, t, step, low ? st.rho_min_id : st.rho_max_id);
    }
    if (hit) {
      write_output(t);
      ++next_out;
    }
    if ((hit || step % static_cast<uint64_t>(cfg.time.history_every) == 0) && !write_history(t, step, dt))
      fail("a species concentration became NaN or Inf (try a smaller dt, diffusion_factor or reaction_factor)", t, step,
           0xFFFFFFFFu);
    progress.update(t, step, dt, sum.particles, hit && next_out == schedule.size());
    if (const int sig = stop_signals.received()) {
      progress.finish();
      checkpoint();
      throw Interrupted(sig, "stopped by signal " + std::to_string(sig) + " at step " + std::to_string(step) +
                                 ", t = " + std::to_string(t) + "; checkpoint written to " +
                                 checkpoint_path(sum.output_dir).string() + " (continue with --restart)");
    }
    const bool sim_due = t >= next_ck_sim * (1 - 1e-12);
    const bool wall_due = ck_wall > 0 && std::chrono::duration<double>(Clock::now() - last_ck_wall).count() >= ck_wall;
    if (sim_due || wall_due) {
      checkpoint();
      while (next_ck_sim <= t * (1 + 1e-12)) next_ck_sim += ck_sim;
      last_ck_wall = Clock::now();
    }
  }
  progress.finish();
  checkpoint();
  sum.steps = step;
  sum.time = t;
  sum.wall_seconds = std::chrono::duration<double>(Clock::now() - wall_start).count();
  if (!opt.quiet)
    std::fprintf(stderr, "porosph: done: %llu steps to t = %g in %.1f s (%.3g particle-steps/s); %d outputs in %s\n",
                 static_cast<unsigned long long>(sum.steps), sum.time, sum.wall_seconds,
                 sum.steps * static_cast<double>(sum.particles) / sum.wall_seconds, frame, pvd.path().string().c_str());
  if (!opt.quiet && phys.skin > 0)
    std::fprintf(stderr, "porosph: neighbour skin %g of the support: %llu cell sorts since the start or restart\n",
                 phys.skin, static_cast<unsigned long long>(backend->sorts()));
  return sum;
}

}  // namespace porosph
