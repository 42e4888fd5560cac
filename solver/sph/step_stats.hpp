#pragma once
// Per-step reductions: what the time-step control and the blow-up checks need, and the totals that go
// to history.csv.
#include "core/particle_tag.hpp"

namespace porosph {

struct StepStats {
  double v_max2 = 0, a_max2 = 0;
  double rho_min = 1e300, rho_max = -1e300;  // density over the phase's reference density
  uint32_t rho_min_id = 0, rho_max_id = 0;
  uint32_t non_finite = 0;  // fluid particles with NaN/Inf in position, velocity or density
  uint32_t lost = 0;        // particles outside the grid in a non-periodic direction
  uint32_t first_bad_id = 0xFFFFFFFFu;
  // With a skin: the farthest any particle lies outside the cell it was last sorted into (CellKeyFunctor::
  // drift). In what was padding, so that StepStats and checkpoints keep their size.
  float drift = 0;

  PSPH_HD static StepStats combine(const StepStats& a, const StepStats& b) {
    StepStats r;
    r.v_max2 = a.v_max2 > b.v_max2 ? a.v_max2 : b.v_max2;
    r.a_max2 = a.a_max2 > b.a_max2 ? a.a_max2 : b.a_max2;
    const bool amin = a.rho_min < b.rho_min || (a.rho_min == b.rho_min && a.rho_min_id < b.rho_min_id);
    const bool amax = a.rho_max > b.rho_max || (a.rho_max == b.rho_max && a.rho_max_id < b.rho_max_id);
    r.rho_min = amin ? a.rho_min : b.rho_min;
    r.rho_min_id = amin ? a.rho_min_id : b.rho_min_id;
    r.rho_max = amax ? a.rho_max : b.rho_max;
    r.rho_max_id = amax ? a.rho_max_id : b.rho_max_id;
    r.non_finite = a.non_finite + b.non_finite;
    r.lost = a.lost + b.lost;
    r.first_bad_id = a.first_bad_id < b.first_bad_id ? a.first_bad_id : b.first_bad_id;
    r.drift = a.drift > b.drift ? a.drift : b.drift;
    return r;
  }
};

struct Totals {
  double kinetic = 0;
  double mass[kMaxPhases] = {};
  double momentum[3] = {};

  PSPH_HD static Totals combine(const Totals& a, const Totals& b) {
    Totals r;
    r.kinetic = a.kinetic + b.kinetic;
    for (int p = 0; p < kMaxPhases; ++p) r.mass[p] = a.mass[p] + b.mass[p];
    for (int d = 0; d < 3; ++d) r.momentum[d] = a.momentum[d] + b.momentum[d];
    return r;
  }
};

// Species amounts sum_i V0_i C_s,i over fluid particles (V0 = m/rho0: physics/diffusion.hpp), for history.csv.
struct SpeciesTotals {
  double amount[kMaxSpecies] = {};

  PSPH_HD static SpeciesTotals combine(const SpeciesTotals& a, const SpeciesTotals& b) {
    SpeciesTotals r;
    for (int s = 0; s < kMaxSpecies; ++s) r.amount[s] = a.amount[s] + b.amount[s];
    return r;
  }
};

// Wall-clock seconds spent per stage of the step, accumulated when timing is on (benchmarks).
struct StageTimes {
  enum Stage { neighbours = 0, continuity, walls, momentum, integrate, reductions, species, count };
  double seconds[count] = {};
  uint64_t steps = 0;
  static const char* name(int s) {
    static const char* n[count] = {"neighbours", "continuity", "walls",  "momentum",
                                   "integrate",  "reductions", "species"};
    return n[s];
  }
};

struct CombineStats {
  PSPH_HD StepStats operator()(const StepStats& a, const StepStats& b) const { return StepStats::combine(a, b); }
};
struct CombineTotals {
  PSPH_HD Totals operator()(const Totals& a, const Totals& b) const { return Totals::combine(a, b); }
};
struct CombineSpeciesTotals {
  PSPH_HD SpeciesTotals operator()(const SpeciesTotals& a, const SpeciesTotals& b) const {
    return SpeciesTotals::combine(a, b);
  }
};

}  // namespace porosph
