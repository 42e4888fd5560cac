#pragma once
// The SPH time step, written once for every backend. An Exec (OmpExec, CudaExec) supplies memory,
// parallel loops, reductions and the cell sort; the functors in this folder supply the physics.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "sph/cell_keys.hpp"
#include "sph/fluid_pressure.hpp"
#include "sph/integrator.hpp"
#include "sph/particle_set.hpp"
#include "sph/passes.hpp"
#include "sph/reductions.hpp"
#include "sph/smoothing_length_pass.hpp"
#include "sph/species_state.hpp"
#include "sph/step_end.hpp"
#include "sph/stepper_state.hpp"
#include "sph/wall_pass.hpp"

namespace porosph {

template <int D, class Real, class Exec>
class Stepper {
 public:
  template <class T>
  using Buf = typename Exec::template Buffer<T>;
  using L4 = Lanes4<Real>;

  Stepper(Exec& exec, const CellGrid<D, Real>& grid, const SphParams<D, Real>& params,
          Integrator integrator = Integrator::symplectic, int verlet_reset = 40,
          const SpeciesParams<Real>& species = SpeciesParams<Real>{}, bool fixed_terms = true)
      : exec_(exec),
        grid_(grid),
        params_(params),
        integrator_(integrator),
        verlet_reset_(verlet_reset),
        species_(exec, species),
        fixed_terms_(fixed_terms) {}

  const SphParams<D, Real>& params() const { return params_; }
  uint32_t size() const { return n_; }
  // The terms the fluid sweeps are built for: a set of one phase only for particles of one mass
  // (sph/term_set.hpp).
  TermSet term_set() const { return term_set_of(params_, fixed_terms_, one_mass()); }

  // Uploads particles (any order).
  void upload(const ParticleSet& ps) {
    allocate(static_cast<uint32_t>(ps.size()));
    std::vector<Real> tmp(n_);
    for (uint32_t i = 0; i < n_; ++i) tmp[i] = static_cast<Real>(ps.mass[i]);
    exec_.upload(mass_, tmp.data(), n_);
    std::vector<L4> slot(n_);
    auto vel_slot = [&](uint32_t i, double w) {
      L4 a{};
      for (int d = 0; d < D; ++d) a.c[d] = static_cast<Real>(ps.vel[d][i]);
      a.c[3] = static_cast<Real>(w);
      return a;
    };
    for (uint32_t i = 0; i < n_; ++i) slot[i] = vel_slot(i, 0.0);
    exec_.upload(vp_, slot.data(), n_);
    if (integrator_ == Integrator::verlet) {
      for (uint32_t i = 0; i < n_; ++i) slot[i] = vel_slot(i, ps.rho[i]);
      exec_.upload(prev_, slot.data(), n_);
    }
    for (uint32_t i = 0; i < n_; ++i) slot[i] = L4{{Real(0), Real(0), Real(0), static_cast<Real>(ps.rho[i])}};
    if (grid_.cell_relative) {
      // the host bins the initial positions (double) into cell keys and offsets from the cell corners
      std::vector<uint32_t> key(n_);
      for (uint32_t i = 0; i < n_; ++i) {
        double x[D];
        Real r[D];
        for (int d = 0; d < D; ++d) x[d] = ps.pos[d][i];
        bin_point(grid_, x, Tag::is_wall(ps.tag[i]), key[i], r);
        for (int d = 0; d < D; ++d) slot[i].c[d] = r[d];
      }
      exec_.upload(key_, key.data(), n_);
    } else {
      for (int d = 0; d < D; ++d) exec_.upload(pos_[d], ps.pos[d].data(), n_);
    }
    exec_.upload(xr_, slot.data(), n_);
    exec_.upload(tag_, ps.tag.data(), n_);
    exec_.upload(id_, ps.id.data(), n_);
    if (params_.mp.variable_h) exec_.fill(hsml_, n_, params_.h);
    species_.upload(ps, params_);
    set_mass0(tmp.data());
    refresh_pressures();
    verlet_count_ = 0;
    bin();
    last_stats_ = compute_stats();  // dv/dt is still zero
    sorts_ = 0;
    sort_and_permute();
  }

  // One step of size dt (see sph/integrator.hpp).
  StepStats step(double dt) { return integrator_ == Integrator::verlet ? step_verlet(dt) : step_symplectic(dt); }

  StepStats step_verlet(double dt) {
    const auto v = view();
    lap();
    update_smoothing_length();
    species_.step(v, params_, dt, prev_.data());
    lap(StageTimes::species);
    exec_.for_each(n_, WallPassFunctor<D, Real>{v, params_});
    lap(StageTimes::walls);
    sweep<FusedPass>();
    lap(StageTimes::momentum);
    const bool euler = verlet_count_ % verlet_reset_ == 0;
    ++verlet_count_;
    return finish_step(VerletUpdateFunctor<D, Real>{v, params_, prev_.data(), dt, euler});
  }

  StepStats step_symplectic(double dt) {
    const auto v = view();
    lap();
    update_smoothing_length();
    species_.step(v, params_, dt, nullptr);
    lap(StageTimes::species);
    sweep<ContinuityPass>();
    lap(StageTimes::continuity);
    exec_.for_each(n_, DensityUpdateFunctor<D, Real>{v, params_, static_cast<Real>(dt)});
    lap(StageTimes::integrate);
    exec_.for_each(n_, WallPassFunctor<D, Real>{v, params_});
    lap(StageTimes::walls);
    sweep<MomentumPass>();
    lap(StageTimes::momentum);
    return finish_step(AdvanceFunctor<D, Real>{v, params_, dt});
  }

  // Integration, new cell keys and the step's statistics in one pass (step_end.hpp; the statistics before
  // the re-sort, which lends dv/dt's array to the sort as scratch), then the re-sort. In the stage times
  // the pass counts as integration. The re-sort is queued before the host waits for the statistics, so
  // that the device does not stand idle while they travel and the host queues the next kernels.
  template <class Integrate>
  StepStats finish_step(const Integrate& integrate) {
    const auto stats =
        exec_.reduce_begin(n_, StepStats{},
                           StepEndFunctor<D, Real, Integrate>{integrate, CellKeyFunctor<D, Real>{view()},
                                                              StepStatsFunctor<D, Real>{view(), params_}},
                           CombineStats{});
    lap(StageTimes::integrate);
    if (!(grid_.skin > 0)) {
      sort_and_permute();
      last_stats_ = stats.get();
    } else {
      // With a skin the host must see the drift before it knows whether to re-sort (CellGrid::skin); a
      // thousandth of the skin is kept back for the rounding of the drift.
      last_stats_ = stats.get();
      if (!(2 * static_cast<double>(last_stats_.drift) <= 0.999 * static_cast<double>(grid_.skin))) resort();
    }
    lap(StageTimes::neighbours);
    if (timing_) ++times_.steps;
    return last_stats_;
  }

  // Cell sorts since the upload or restore, the first included (fewer than steps + 1 with a skin).
  uint64_t sorts() const { return sorts_; }

  // Stage timing synchronises the device after every stage: for benchmarks, off by default.
  void enable_timing(bool on) { timing_ = on; }
  const StageTimes& stage_times() const { return times_; }

  // The statistics of the last step (of the uploaded or restored state before the first).
  StepStats stats() const { return last_stats_; }
  Totals totals() { return exec_.reduce(n_, Totals{}, TotalsFunctor<D, Real>{view()}, CombineTotals{}); }
  SpeciesTotals species_totals() { return species_.totals(view(), params_); }

  // The full state in the current particle order (for checkpoints), and its restoration: a restored
  // stepper continues exactly as the one that saved (the re-sort of a sorted order is the identity).
  StepperState save_state() {
    StepperState st;
    st.dim = D;
    st.real_size = sizeof(Real);
    st.n = n_;
    st.counter = verlet_count_;
    for_each_state_array([&](const std::string& name, auto& buf) {
      using T = typename std::remove_reference_t<decltype(buf)>::value_type;
      StateArray a;
      a.name = name;
      a.element_size = sizeof(T);
      a.bytes.resize(size_t(n_) * sizeof(T));
      exec_.download(reinterpret_cast<T*>(a.bytes.data()), buf, n_);
      st.arrays.push_back(std::move(a));
    });
    StateArray a;
    a.name = "step_stats";
    a.element_size = sizeof(StepStats);
    a.bytes.resize(sizeof(StepStats));
    std::memcpy(a.bytes.data(), &last_stats_, sizeof(StepStats));
    st.arrays.push_back(std::move(a));
    return st;
  }

  void restore_state(const StepperState& st) {
    if (st.dim != D || st.real_size != sizeof(Real))
      throw std::invalid_argument("the checkpoint was written by a " + std::to_string(st.dim) + "D backend with " +
                                  std::to_string(8 * st.real_size) + "-bit reals; this backend is " +
                                  std::to_string(D) + "D with " + std::to_string(8 * sizeof(Real)) + "-bit reals");
    allocate(st.n);
    verlet_count_ = st.counter;
    auto find = [&](const std::string& name) -> const StateArray* {
      for (const auto& x : st.arrays)
        if (x.name == name) return &x;
      return nullptr;
    };
    size_t used = 0;
    for_each_state_array([&](const std::string& name, auto& buf) {
      using T = typename std::remove_reference_t<decltype(buf)>::value_type;
      const StateArray* a = find(name);
      if (!a || a->element_size != sizeof(T) || a->bytes.size() != size_t(n_) * sizeof(T))
        throw std::invalid_argument("the checkpoint lacks array '" + name + "' of " + std::to_string(n_) +
                                    " elements of " + std::to_string(sizeof(T)) + " bytes");
      exec_.upload(buf, reinterpret_cast<const T*>(a->bytes.data()), n_);
      ++used;
    });
    const StateArray* stats = find("step_stats");
    if (!stats || stats->bytes.size() != sizeof(StepStats))
      throw std::invalid_argument("the checkpoint lacks the statistics of its last step ('step_stats')");
    std::memcpy(&last_stats_, stats->bytes.data(), sizeof(StepStats));
    if (used + 1 != st.arrays.size())
      throw std::invalid_argument("the checkpoint holds arrays this case does not use (other physics switches?)");
    set_mass0(reinterpret_cast<const Real*>(find("mass")->bytes.data()));  // checked by the loop above
    refresh_pressures();  // a checkpoint of an older version holds the pressures of the step before
    // With a skin the saved keys are those of the last sort, and re-sorting them keeps the order, so the
    // run goes on as if uninterrupted; binning afresh would re-sort early.
    if (!(grid_.skin > 0)) bin();
    sorts_ = 0;
    sort_and_permute();
  }

  // Copies the state back in id order.
  void download(ParticleSet& ps) {
    ps.dim = D;
    std::vector<uint32_t> id(n_), tag(n_);
    exec_.download(id.data(), id_, n_);
    exec_.download(tag.data(), tag_, n_);
    std::vector<double> dbuf(n_);
    std::vector<Real> rbuf(n_);
    auto place = [&](std::vector<double>& dst, auto& src_host) {
      dst.assign(n_, 0.0);
      for (uint32_t i = 0; i < n_; ++i) dst[id[i]] = static_cast<double>(src_host[i]);
    };
    std::vector<uint32_t> key;
    if (grid_.cell_relative) {
      key.resize(n_);
      exec_.download(key.data(), key_, n_);
    }
    std::vector<L4> xr(n_), vp(n_);
    exec_.download(xr.data(), xr_, n_);
    exec_.download(vp.data(), vp_, n_);
    for (int d = 0; d < 3; ++d) {
      if (d < D) {
        if (grid_.cell_relative) {
          for (uint32_t i = 0; i < n_; ++i) {
            int c[D];
            if (key[i] == grid_.lost_key()) {
              dbuf[i] = std::nan("");
              continue;
            }
            grid_.cell_of_key(grid_.cell_of_sort_key(key[i]), c);
            dbuf[i] = grid_.cell_origin(c[d], d) + static_cast<double>(xr[i].c[d]);
          }
        } else {
          exec_.download(dbuf.data(), pos_[d], n_);
        }
        // with a skin a particle may have drifted past a periodic end since its last sort
        if (grid_.skin > 0)
          for (uint32_t i = 0; i < n_; ++i) dbuf[i] = grid_.wrap(dbuf[i], d);
        place(ps.pos[d], dbuf);
        for (uint32_t i = 0; i < n_; ++i) rbuf[i] = vp[i].c[d];
        place(ps.vel[d], rbuf);
      } else {
        ps.pos[d].assign(n_, 0.0);
        ps.vel[d].assign(n_, 0.0);
      }
    }
    for (uint32_t i = 0; i < n_; ++i) rbuf[i] = xr[i].c[3];
    place(ps.rho, rbuf);
    exec_.download(rbuf.data(), mass_, n_);
    place(ps.mass, rbuf);
    if (params_.mp.variable_h) {
      exec_.download(rbuf.data(), hsml_, n_);
      place(ps.h, rbuf);
    } else {
      ps.h.clear();
    }
    ps.tag.assign(n_, 0);
    ps.id.resize(n_);
    for (uint32_t i = 0; i < n_; ++i) {
      ps.tag[id[i]] = tag[i];
      ps.id[i] = i;
    }
    species_.download(ps, id);
  }

  ParticleView<D, Real> view() {
    ParticleView<D, Real> v;
    v.n = n_;
    for (int d = 0; d < D; ++d) {
      v.pos[d] = grid_.cell_relative ? nullptr : pos_[d].data();
      v.xsph[d] = params_.xsph ? xsph_[d].data() : nullptr;
      v.shift[d] = params_.mp.shifting ? shift_[d].data() : nullptr;
    }
    v.xr = xr_.data();
    v.vp = vp_.data();
    v.ad = ad_.data();
    v.hsml = params_.mp.variable_h ? hsml_.data() : nullptr;
    v.mass = mass_.data();
    v.mass0 = mass0_;
    v.ref_volume = species_.ref_volume();
    v.tag = tag_.data();
    v.key = key_.data();
    v.id = id_.data();
    v.cell_begin = cell_begin_.data();
    v.grid = grid_;
    return v;
  }

 private:
  // The fluid's pressures from its densities (sph/fluid_pressure.hpp), where the densities or the EOS
  // came from outside the step.
  void refresh_pressures() {
    if (n_ > 0) exec_.for_each(n_, FluidPressureFunctor<D, Real>{view(), params_});
  }

  // Adaptive smoothing length from the positions of this step (Sigalotti et al. 2006): pilot sweep,
  // log-mean reduction, update. Permuted with the particles only for the outputs and checkpoints.
  void update_smoothing_length() {
    if (!params_.mp.variable_h) return;
    const auto v = view();
    exec_.for_each(n_, PilotDensityPass<D, Real>{v, params_});
    const LogSum ls = exec_.reduce(n_, LogSum{}, LogPilotFunctor<D, Real>{v}, CombineLogSum{});
    const Real log_mean = static_cast<Real>(ls.count ? ls.sum / static_cast<double>(ls.count) : 0.0);
    exec_.for_each(n_, SmoothingLengthUpdate<D, Real>{v, params_, log_mean});
    lap(StageTimes::neighbours);
  }

  // A fluid sweep built for the case's terms (sph/term_set.hpp).
  template <template <int, class, TermSet> class Pass>
  void sweep() {
    with_term_set(term_set(), [&](auto t) { exec_.for_each(n_, Pass<D, Real, decltype(t)::value>{view(), params_}); });
  }

  StepStats compute_stats() {
    return exec_.reduce(n_, StepStats{}, StepStatsFunctor<D, Real>{view(), params_}, CombineStats{});
  }

  // Cell keys from the positions of this step.
  void bin() { exec_.for_each(n_, CellKeyFunctor<D, Real>{view()}); }

  // With a skin: the cells of the positions now, and the sort by them.
  void resort() {
    bin();
    sort_and_permute();
  }

  // Sort by cell key, reorder particle data, cell ranges. dv/dt and drho/dt are dead here (the next step
  // recomputes them before any use), so their array is the scratch: the sort's alternate keys and values,
  // then each gather's target.
  void sort_and_permute() {
    static_assert(sizeof(L4) >= 2 * sizeof(uint32_t) && sizeof(L4) >= sizeof(double), "scratch too small");
    uint32_t* words = reinterpret_cast<uint32_t*>(ad_.data());
    ++sorts_;
    if (grid_.x_bits) exec_.for_each(n_, XOrderKeyFunctor<D, Real>{view()});
    exec_.sort_cells(n_, grid_.key_count(), key_.data(), perm_.data(), cell_begin_.data(), words, words + n_,
                     grid_.x_bits);
    for (int d = 0; d < D; ++d)
      if (!grid_.cell_relative) permute(pos_[d]);
    permute(xr_);
    permute(vp_);
    if (integrator_ == Integrator::verlet) permute(prev_);
    if (!one_mass()) permute(mass_);            // particles of one mass: the permuted array would be the same
    if (params_.mp.variable_h) permute(hsml_);  // for the outputs: the next step recomputes it
    permute(tag_);
    permute(id_);
    species_.permute([&](Buf<Real>& a) { permute(a); });
  }

  // Every array, sized for n particles and zeroed where nothing is uploaded.
  void allocate(uint32_t n) {
    n_ = n;
    for (int d = 0; d < D; ++d) {
      if (!grid_.cell_relative) pos_[d] = exec_.template alloc<double>(n_);
      if (params_.xsph) {
        xsph_[d] = exec_.template alloc<Real>(n_);
        exec_.fill(xsph_[d], n_, Real(0));
      }
      if (params_.mp.shifting) {
        shift_[d] = exec_.template alloc<Real>(n_);
        exec_.fill(shift_[d], n_, Real(0));
      }
    }
    xr_ = exec_.template alloc<L4>(n_);
    vp_ = exec_.template alloc<L4>(n_);
    ad_ = exec_.template alloc<L4>(n_);
    exec_.fill(ad_, n_, L4{});
    if (integrator_ == Integrator::verlet) prev_ = exec_.template alloc<L4>(n_);
    if (params_.mp.variable_h) hsml_ = exec_.template alloc<Real>(n_);
    mass_ = exec_.template alloc<Real>(n_);
    tag_ = exec_.template alloc<uint32_t>(n_);
    id_ = exec_.template alloc<uint32_t>(n_);
    key_ = exec_.template alloc<uint32_t>(n_);
    perm_ = exec_.template alloc<uint32_t>(n_);
    cell_begin_ = exec_.template alloc<uint32_t>(grid_.key_count() + 1);
    species_.allocate(n_);
  }

  // The arrays that make up the state (everything else is recomputed by a step or a re-sort).
  template <class F>
  void for_each_state_array(F&& f) {
    static const char* axis[3] = {"x", "y", "z"};
    for (int d = 0; d < D; ++d) {
      if (!grid_.cell_relative) f(std::string("pos_") + axis[d], pos_[d]);
      if (params_.xsph) f(std::string("xsph_") + axis[d], xsph_[d]);
      if (params_.mp.shifting) f(std::string("shift_") + axis[d], shift_[d]);
    }
    f("position_density", xr_);
    f("velocity_pressure", vp_);
    if (integrator_ == Integrator::verlet) f("previous_velocity_density", prev_);
    f("key", key_);
    if (params_.mp.variable_h) f("hsml", hsml_);
    f("mass", mass_);
    f("tag", tag_);
    f("id", id_);
    species_.for_each_state_array(f);
  }

  // ParticleView::mass0 from the masses just uploaded: one for all, unless a miscible species changes them
  // (MiscibleUpdate).
  void set_mass0(const Real* mass) {
    const bool one =
        n_ > 0 && !species_.ref_volume() && std::all_of(mass, mass + n_, [&](Real m) { return m == mass[0]; });
    mass0_ = one ? mass[0] : Real(0);
  }
  // Every particle has the mass mass0_, and keeps it.
  bool one_mass() const { return mass0_ > Real(0); }

  void lap(int stage = -1) {
    if (!timing_) return;
    exec_.synchronize();
    const auto now = std::chrono::steady_clock::now();
    if (stage >= 0) times_.seconds[stage] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

  // A slot array trades places with the scratch; any other array is gathered into the scratch and copied back.
  void permute(Buf<L4>& a) {
    exec_.gather(ad_.data(), a.data(), perm_.data(), n_);
    std::swap(a, ad_);
  }
  template <class T>
  void permute(Buf<T>& a) {
    exec_.permute(a, perm_.data(), n_, reinterpret_cast<T*>(ad_.data()));
  }

  Exec& exec_;
  CellGrid<D, Real> grid_;
  SphParams<D, Real> params_;
  Integrator integrator_;
  int verlet_reset_;
  uint64_t verlet_count_ = 0;
  uint32_t n_ = 0;
  Buf<double> pos_[D];         // absolute positions (CPU backend)
  Buf<L4> xr_, vp_, ad_;       // ParticleView::xr, vp, ad
  Buf<L4> prev_;               // Verlet only: v^{n-1}, rho^{n-1}
  Buf<Real> xsph_[D];          // XSPH (only when on)
  Buf<Real> shift_[D], hsml_;  // shifting, adaptive smoothing length (only when on)
  Buf<Real> mass_;
  Real mass0_ = Real(0);  // ParticleView::mass0
  Buf<uint32_t> tag_, id_, key_, perm_, cell_begin_;
  StepStats last_stats_;
  SpeciesState<D, Real, Exec> species_;
  bool fixed_terms_;  // the fluid sweeps built for the case's terms where one is (sph/term_set.hpp)
  bool timing_ = false;
  uint64_t sorts_ = 0;
  StageTimes times_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace porosph
