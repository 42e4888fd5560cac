#pragma once
// The species arrays of a Stepper (one per species, allocated only when the case has species) and the
// species part of a time step (sph/species_pass.hpp), on any Exec.
#include <string>
#include <vector>

#include "sph/particle_set.hpp"
#include "sph/species_pass.hpp"

namespace porosph {

template <int D, class Real, class Exec>
class SpeciesState {
 public:
  template <class T>
  using Buf = typename Exec::template Buffer<T>;

  SpeciesState(Exec& exec, const SpeciesParams<Real>& sp) : exec_(exec), sp_(sp) {
    for (int g = 0; g < kMaxGroups; ++g) held_ = held_ || sp.wall_fixed[g] != 0;
  }

  bool active() const { return sp_.n > 0; }
  bool miscible() const { return sp_.miscible.species != 0; }
  // Per-particle reference volume V0 = m/rho0 (miscible cases), else null.
  Real* ref_volume() { return miscible() ? ref_volume_.data() : nullptr; }

  // The arrays for n particles (nothing without species).
  void allocate(uint32_t n) {
    if (!active()) return;
    for (int k = 0; k < sp_.n; ++k) {
      c_[k] = exec_.template alloc<Real>(n);
      stage_[k] = exec_.template alloc<Real>(n);
      // The predictor's output, which stage 1 reads times keep = 0: zeroed, since 0 x NaN of fresh GPU memory
      // would be NaN (compute-sanitizer initcheck flagged the read).
      exec_.fill(stage_[k], n, Real(0));
    }
    if (miscible()) ref_volume_ = exec_.template alloc<Real>(n);
  }

  // f(name, buffer) for every array that is part of the state (a checkpoint's; stage_ is scratch).
  template <class F>
  void for_each_state_array(F&& f) {
    if (!active()) return;
    for (int k = 0; k < sp_.n; ++k) f("species_" + std::to_string(k), c_[k]);
    if (miscible()) f(std::string("ref_volume"), ref_volume_);
  }

  // Concentrations of ps (and, when miscible, the reference volumes m/rho0(C)) in the order of ps, into
  // arrays allocate() sized for ps.
  void upload(const ParticleSet& ps, const SphParams<D, Real>& s) {
    if (!active()) return;
    const size_t n = ps.size();
    std::vector<Real> tmp(n);
    for (int k = 0; k < sp_.n; ++k) {
      for (size_t i = 0; i < n; ++i) tmp[i] = static_cast<Real>(ps.conc[k][i]);
      exec_.upload(c_[k], tmp.data(), n);
    }
    if (!miscible()) return;
    for (size_t i = 0; i < n; ++i) {
      Real ci[kMaxSpecies] = {};
      for (int k = 0; k < sp_.n; ++k) ci[k] = static_cast<Real>(ps.conc[k][i]);
      const Real rho_ph = s.phase[Tag::phase(ps.tag[i])].eos.rho0;
      const Real rho0 = Tag::is_fluid(ps.tag[i]) ? mixed_reference_density(sp_.miscible, rho_ph, ci) : rho_ph;
      tmp[i] = static_cast<Real>(ps.mass[i]) / rho0;
    }
    exec_.upload(ref_volume_, tmp.data(), n);
  }

  // Applies permute(buffer) to every array that follows the particles.
  template <class Permute>
  void permute(Permute&& permute) {
    if (!active()) return;
    for (int k = 0; k < sp_.n; ++k) permute(c_[k]);
    if (miscible()) permute(ref_volume_);
  }

  // Advances the concentrations by dt at the current positions (two stages), then the miscible masses.
  void step(const ParticleView<D, Real>& v, const SphParams<D, Real>& s, double dt, Lanes4<Real>* prev) {
    if (!active()) return;
    SpeciesStage<D, Real> stage{v, s, sp_, {}, {}, static_cast<Real>(dt), Real(0), false};
    for (int k = 0; k < sp_.n; ++k) {
      stage.in[k] = c_[k].data();
      stage.out[k] = stage_[k].data();
    }
    ghosts(v, s, stage.in);
    exec_.for_each(v.n, stage);
    for (int k = 0; k < sp_.n; ++k) std::swap(stage.in[k], stage.out[k]);
    stage.keep = Real(0.5);
    stage.last = true;
    ghosts(v, s, stage.in);
    exec_.for_each(v.n, stage);
    if (!miscible()) return;
    MiscibleUpdate<D, Real> up{v, s, sp_, {}, prev};
    for (int k = 0; k < sp_.n; ++k) up.c[k] = c_[k].data();
    exec_.for_each(v.n, up);
  }

  SpeciesTotals totals(const ParticleView<D, Real>& v, const SphParams<D, Real>& s) {
    if (!active()) return SpeciesTotals{};
    SpeciesTotalsFunctor<D, Real> f{v, s, sp_.n, {}};
    for (int k = 0; k < sp_.n; ++k) f.c[k] = c_[k].data();
    return exec_.reduce(v.n, SpeciesTotals{}, f, CombineSpeciesTotals{});
  }

  // Concentrations into ps.conc in id order (id[i]: the id of the particle stored at i).
  void download(ParticleSet& ps, const std::vector<uint32_t>& id) {
    const size_t n = id.size();
    ps.conc.assign(static_cast<size_t>(sp_.n), std::vector<double>(n, 0.0));
    std::vector<Real> buf(n);
    for (int k = 0; k < sp_.n; ++k) {
      exec_.download(buf.data(), c_[k], n);
      for (size_t i = 0; i < n; ++i) ps.conc[k][id[i]] = static_cast<double>(buf[i]);
    }
  }

 private:
  // Wall ghost values of the held species in the arrays a stage reads (only if some wall holds one).
  void ghosts(const ParticleView<D, Real>& v, const SphParams<D, Real>& s, Real* const (&arrays)[kMaxSpecies]) {
    if (!held_) return;
    SpeciesWallGhost<D, Real> g{v, s, sp_, {}};
    for (int k = 0; k < sp_.n; ++k) g.c[k] = arrays[k];
    exec_.for_each(v.n, g);
  }

  Exec& exec_;
  SpeciesParams<Real> sp_;
  bool held_ = false;
  Buf<Real> c_[kMaxSpecies], stage_[kMaxSpecies], ref_volume_;
};

}  // namespace porosph
