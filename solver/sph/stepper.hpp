#pragma once
// The SPH time step, written once for every backend. An Exec (OmpExec, CudaExec) supplies memory,
// parallel loops, reductions and the cell sort; the functors in this folder supply the physics.
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "sph/cell_keys.hpp"
#include "sph/integrator.hpp"
#include "sph/particle_set.hpp"
#include "sph/passes.hpp"
#include "sph/reductions.hpp"
#include "sph/smoothing_length_pass.hpp"
#include "sph/species_state.hpp"
#include "sph/stepper_state.hpp"
#include "sph/wall_pass.hpp"

namespace porosph {

template <int D, class Real, class Exec>
class Stepper {
 public:
  template <class T>
  using Buf = typename Exec::template Buffer<T>;

  Stepper(Exec& exec, const CellGrid<D, Real>& grid, const SphParams<D, Real>& params,
          Integrator integrator = Integrator::symplectic, int verlet_reset = 40,
          const SpeciesParams<Real>& species = SpeciesParams<Real>{})
      : exec_(exec),
        grid_(grid),
        params_(params),
        integrator_(integrator),
        verlet_reset_(verlet_reset),
        species_(exec, species) {}

  void set_params(const SphParams<D, Real>& params) { params_ = params; }
  const SphParams<D, Real>& params() const { return params_; }
  uint32_t size() const { return n_; }

  // Uploads particles (any order).
  void upload(const ParticleSet& ps) {
    allocate(static_cast<uint32_t>(ps.size()));
    std::vector<Real> tmp(n_);
    auto up_real = [&](Buf<Real>& b, const std::vector<double>& src) {
      for (uint32_t i = 0; i < n_; ++i) tmp[i] = static_cast<Real>(src[i]);
      exec_.upload(b, tmp.data(), n_);
    };
    for (int d = 0; d < D; ++d) {
      if (!grid_.cell_relative) exec_.upload(pos_[d], ps.pos[d].data(), n_);
      up_real(vel_[d], ps.vel[d]);
      if (integrator_ == Integrator::verlet) up_real(vel_prev_[d], ps.vel[d]);
    }
    up_real(rho_, ps.rho);
    if (integrator_ == Integrator::verlet) up_real(rho_prev_, ps.rho);
    up_real(mass_, ps.mass);
    exec_.upload(tag_, ps.tag.data(), n_);
    exec_.upload(id_, ps.id.data(), n_);
    if (grid_.cell_relative) upload_cell_positions(ps);
    if (params_.mp.variable_h) exec_.fill(hsml_, n_, params_.h);
    species_.upload(ps, params_);
    verlet_count_ = 0;
    rebuild();
  }

  // One step of size dt (see sph/integrator.hpp).
  StepStats step(double dt) { return integrator_ == Integrator::verlet ? step_verlet(dt) : step_symplectic(dt); }

  StepStats step_verlet(double dt) {
    const auto v = view();
    lap();
    update_smoothing_length();
    species_.step(v, params_, dt, rho_prev_.data());
    lap(StageTimes::species);
    exec_.for_each(n_, WallPassFunctor<D, Real>{v, params_});
    lap(StageTimes::walls);
    exec_.for_each(n_, FusedPass<D, Real>{v, params_});
    lap(StageTimes::momentum);
    VerletUpdateFunctor<D, Real> up{v, params_, {}, rho_prev_.data(), dt, verlet_count_ % verlet_reset_ == 0};
    for (int d = 0; d < D; ++d) up.vel_prev[d] = vel_prev_[d].data();
    exec_.for_each(n_, up);
    ++verlet_count_;
    lap(StageTimes::integrate);
    return finish_step();
  }

  StepStats step_symplectic(double dt) {
    const auto v = view();
    lap();
    update_smoothing_length();
    species_.step(v, params_, dt, nullptr);
    lap(StageTimes::species);
    exec_.for_each(n_, ContinuityPass<D, Real>{v, params_});
    lap(StageTimes::continuity);
    exec_.for_each(n_, DensityUpdateFunctor<D, Real>{v, static_cast<Real>(dt)});
    lap(StageTimes::integrate);
    exec_.for_each(n_, WallPassFunctor<D, Real>{v, params_});
    lap(StageTimes::walls);
    exec_.for_each(n_, MomentumPass<D, Real>{v, params_});
    lap(StageTimes::momentum);
    exec_.for_each(n_, AdvanceFunctor<D, Real>{v, params_, dt});
    lap(StageTimes::integrate);
    return finish_step();
  }

  StepStats finish_step() {
    rebuild();
    lap(StageTimes::neighbours);
    const StepStats st = stats();
    lap(StageTimes::reductions);
    if (timing_) ++times_.steps;
    return st;
  }

  // Stage timing synchronises the device after every stage: for benchmarks, off by default.
  void enable_timing(bool on) { timing_ = on; }
  const StageTimes& stage_times() const { return times_; }

  StepStats stats() {
    return exec_.reduce(n_, StepStats{}, StepStatsFunctor<D, Real>{view(), params_}, CombineStats{});
  }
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
    return st;
  }

  void restore_state(const StepperState& st) {
    if (st.dim != D || st.real_size != sizeof(Real))
      throw std::invalid_argument("the checkpoint was written by a " + std::to_string(st.dim) + "D backend with " +
                                  std::to_string(8 * st.real_size) + "-bit reals; this backend is " +
                                  std::to_string(D) + "D with " + std::to_string(8 * sizeof(Real)) + "-bit reals");
    allocate(st.n);
    verlet_count_ = st.counter;
    size_t used = 0;
    for_each_state_array([&](const std::string& name, auto& buf) {
      using T = typename std::remove_reference_t<decltype(buf)>::value_type;
      const StateArray* a = nullptr;
      for (const auto& x : st.arrays)
        if (x.name == name) a = &x;
      if (!a || a->element_size != sizeof(T) || a->bytes.size() != size_t(n_) * sizeof(T))
        throw std::invalid_argument("the checkpoint lacks array '" + name + "' of " + std::to_string(n_) +
                                    " elements of " + std::to_string(sizeof(T)) + " bytes");
      exec_.upload(buf, reinterpret_cast<const T*>(a->bytes.data()), n_);
      ++used;
    });
    if (used != st.arrays.size())
      throw std::invalid_argument("the checkpoint holds arrays this case does not use (other physics switches?)");
    rebuild();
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
    for (int d = 0; d < 3; ++d) {
      if (d < D) {
        if (grid_.cell_relative) {
          exec_.download(rbuf.data(), rel_[d], n_);
          for (uint32_t i = 0; i < n_; ++i) {
            int c[D];
            if (key[i] == grid_.lost_key()) {
              dbuf[i] = std::nan("");
              continue;
            }
            grid_.cell_of_key(grid_.cell_of_sort_key(key[i]), c);
            dbuf[i] = grid_.cell_origin(c[d], d) + static_cast<double>(rbuf[i]);
          }
        } else {
          exec_.download(dbuf.data(), pos_[d], n_);
        }
        place(ps.pos[d], dbuf);
        exec_.download(rbuf.data(), vel_[d], n_);
        place(ps.vel[d], rbuf);
      } else {
        ps.pos[d].assign(n_, 0.0);
        ps.vel[d].assign(n_, 0.0);
      }
    }
    exec_.download(rbuf.data(), rho_, n_);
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
      v.rel[d] = rel_[d].data();
      v.vel[d] = vel_[d].data();
      v.acc[d] = acc_[d].data();
      v.xsph[d] = params_.xsph ? xsph_[d].data() : nullptr;
      v.shift[d] = params_.mp.shifting ? shift_[d].data() : nullptr;
    }
    v.hsml = params_.mp.variable_h ? hsml_.data() : nullptr;
    v.rho = rho_.data();
    v.pressure = pressure_.data();
    v.drho = drho_.data();
    v.mass = mass_.data();
    v.ref_volume = species_.ref_volume();
    v.tag = tag_.data();
    v.key = key_.data();
    v.id = id_.data();
    v.cell_start = cell_start_.data();
    v.cell_end = cell_end_.data();
    v.grid = grid_;
    return v;
  }

 private:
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

  // Cell keys, sort by cell, reorder particle data, cell ranges.
  void rebuild() {
    exec_.for_each(n_, CellKeyFunctor<D, Real>{view()});
    // tmp_u_ is free until the reordering below, so the sort may use it
    exec_.sort_cells(n_, grid_.key_count(), key_.data(), perm_.data(), cell_start_.data(), cell_end_.data(),
                     tmp_u_.data());
    for (int d = 0; d < D; ++d) {
      if (!grid_.cell_relative) permute(pos_[d], tmp_d_);
      permute(rel_[d], tmp_r_);
      permute(vel_[d], tmp_r_);
    }
    permute(rho_, tmp_r_);
    permute(mass_, tmp_r_);
    if (params_.mp.variable_h) permute(hsml_, tmp_r_);  // for the outputs: the next step recomputes it
    if (integrator_ == Integrator::verlet) {
      for (int d = 0; d < D; ++d) permute(vel_prev_[d], tmp_r_);
      permute(rho_prev_, tmp_r_);
    }
    permute(tag_, tmp_u_);
    permute(id_, tmp_u_);
    species_.permute([&](Buf<Real>& a) { permute(a, tmp_r_); });
  }

  // Every array, sized for n particles and zeroed where nothing is uploaded.
  void allocate(uint32_t n) {
    n_ = n;
    const bool cell_mode = grid_.cell_relative;
    for (int d = 0; d < D; ++d) {
      if (!cell_mode) pos_[d] = exec_.template alloc<double>(n_);
      rel_[d] = exec_.template alloc<Real>(n_);
      vel_[d] = exec_.template alloc<Real>(n_);
      acc_[d] = exec_.template alloc<Real>(n_);
      exec_.fill(acc_[d], n_, Real(0));
      if (params_.xsph) {
        xsph_[d] = exec_.template alloc<Real>(n_);
        exec_.fill(xsph_[d], n_, Real(0));
      }
      if (params_.mp.shifting) {
        shift_[d] = exec_.template alloc<Real>(n_);
        exec_.fill(shift_[d], n_, Real(0));
      }
      if (integrator_ == Integrator::verlet) vel_prev_[d] = exec_.template alloc<Real>(n_);
    }
    if (params_.mp.variable_h) hsml_ = exec_.template alloc<Real>(n_);
    rho_ = exec_.template alloc<Real>(n_);
    if (integrator_ == Integrator::verlet) rho_prev_ = exec_.template alloc<Real>(n_);
    pressure_ = exec_.template alloc<Real>(n_);
    mass_ = exec_.template alloc<Real>(n_);
    drho_ = exec_.template alloc<Real>(n_);
    exec_.fill(drho_, n_, Real(0));
    tag_ = exec_.template alloc<uint32_t>(n_);
    id_ = exec_.template alloc<uint32_t>(n_);
    key_ = exec_.template alloc<uint32_t>(n_);
    perm_ = exec_.template alloc<uint32_t>(n_);
    cell_start_ = exec_.template alloc<uint32_t>(grid_.key_count());
    cell_end_ = exec_.template alloc<uint32_t>(grid_.key_count());
    if (!cell_mode) tmp_d_ = exec_.template alloc<double>(n_);
    tmp_r_ = exec_.template alloc<Real>(n_);
    tmp_u_ = exec_.template alloc<uint32_t>(n_);
    species_.allocate(n_);
  }

  // The arrays that make up the state (everything else is recomputed by a step or a rebuild).
  template <class F>
  void for_each_state_array(F&& f) {
    static const char* axis[3] = {"x", "y", "z"};
    for (int d = 0; d < D; ++d) {
      if (!grid_.cell_relative) f(std::string("pos_") + axis[d], pos_[d]);
      f(std::string("rel_") + axis[d], rel_[d]);
      f(std::string("vel_") + axis[d], vel_[d]);
      f(std::string("acc_") + axis[d], acc_[d]);
      if (params_.xsph) f(std::string("xsph_") + axis[d], xsph_[d]);
      if (params_.mp.shifting) f(std::string("shift_") + axis[d], shift_[d]);
      if (integrator_ == Integrator::verlet) f(std::string("vel_prev_") + axis[d], vel_prev_[d]);
    }
    f("key", key_);
    if (params_.mp.variable_h) f("hsml", hsml_);
    f("rho", rho_);
    if (integrator_ == Integrator::verlet) f("rho_prev", rho_prev_);
    f("drho", drho_);
    f("mass", mass_);
    f("tag", tag_);
    f("id", id_);
    species_.for_each_state_array(f);
  }

  // Cell-relative storage: the host bins the initial positions (double) into cell keys and offsets.
  void upload_cell_positions(const ParticleSet& ps) {
    std::vector<uint32_t> key(n_);
    std::vector<Real> rel[D];
    for (int d = 0; d < D; ++d) rel[d].resize(n_);
    for (uint32_t i = 0; i < n_; ++i) {
      double x[D];
      Real r[D];
      for (int d = 0; d < D; ++d) x[d] = ps.pos[d][i];
      bin_point(grid_, x, Tag::is_wall(ps.tag[i]), key[i], r);
      for (int d = 0; d < D; ++d) rel[d][i] = r[d];
    }
    exec_.upload(key_, key.data(), n_);
    for (int d = 0; d < D; ++d) exec_.upload(rel_[d], rel[d].data(), n_);
  }

  void lap(int stage = -1) {
    if (!timing_) return;
    exec_.synchronize();
    const auto now = std::chrono::steady_clock::now();
    if (stage >= 0) times_.seconds[stage] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

  template <class T>
  void permute(Buf<T>& a, Buf<T>& tmp) {
    exec_.gather(tmp.data(), a.data(), perm_.data(), n_);
    std::swap(a, tmp);
  }

  Exec& exec_;
  CellGrid<D, Real> grid_;
  SphParams<D, Real> params_;
  Integrator integrator_;
  int verlet_reset_;
  uint64_t verlet_count_ = 0;
  uint32_t n_ = 0;
  Buf<Real> vel_prev_[D], rho_prev_;  // Verlet only
  Buf<double> pos_[D];
  Buf<Real> rel_[D], vel_[D], acc_[D], xsph_[D];
  Buf<Real> shift_[D], hsml_;  // shifting, adaptive smoothing length (only when on)
  Buf<Real> rho_, pressure_, drho_, mass_;
  Buf<uint32_t> tag_, id_, key_, perm_, cell_start_, cell_end_;
  Buf<double> tmp_d_;
  Buf<Real> tmp_r_;
  Buf<uint32_t> tmp_u_;
  SpeciesState<D, Real, Exec> species_;
  bool timing_ = false;
  StageTimes times_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace porosph
