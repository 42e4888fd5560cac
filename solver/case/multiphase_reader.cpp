// [physics] multiphase keys, [[pairwise]], [shifting] and [smoothing_length] -> PhysicsSetup::mp.
#include "case/multiphase_reader.hpp"

#include <cmath>
#include <optional>

#include "physics/pairwise_calibration.hpp"

namespace porosph {
namespace {

void require(bool ok, TomlTable& t, const std::string& key, const std::string& message) {
  if (!ok) t.fail(key, message);
}

// One end of a [[pairwise]] entry: a fluid phase or a wall group.
struct Party {
  bool wall;
  int index;
  std::string name;
};

Party party(TomlTable& t, const CaseConfig& c, const std::string& name) {
  int phase = -1, group = -1;
  for (size_t i = 0; i < c.physics.phases.size(); ++i)
    if (c.physics.phases[i].name == name) phase = static_cast<int>(i);
  for (size_t g = 0; g < c.physics.groups.size(); ++g)
    if (c.physics.groups[g].name == name && !c.walls.empty()) group = static_cast<int>(g);
  if (phase >= 0 && group >= 0)
    t.fail("between", "'" + name + "' is both a phase and a wall group: rename one of them");
  if (phase < 0 && group < 0) t.fail("between", "'" + name + "' is neither a phase nor a wall group");
  return phase >= 0 ? Party{false, phase, name} : Party{true, group, name};
}

// The strength table with a record of which entries were set, for the derived keys.
struct Strengths {
  PairwiseSetup& pw;
  bool set_fluid[kMaxPhases][kMaxPhases] = {};
  bool set_wall[kMaxPhases][kMaxGroups] = {};

  bool is_set(const Party& a, const Party& b) const {
    return b.wall ? set_wall[a.index][b.index] : set_fluid[a.index][b.index];
  }
  double get(const Party& a, const Party& b) const {
    return b.wall ? pw.wall[a.index][b.index] : pw.fluid[a.index][b.index];
  }
  void set(const Party& a, const Party& b, double s) {
    if (b.wall) {
      pw.wall[a.index][b.index] = s;
      set_wall[a.index][b.index] = true;
    } else {
      pw.fluid[a.index][b.index] = pw.fluid[b.index][a.index] = s;
      set_fluid[a.index][b.index] = set_fluid[b.index][a.index] = true;
    }
  }
};

struct PairEntry {
  TomlTable* t;
  Party a, b;  // a is always a phase
};

void read_pairwise(TomlTable& top, CaseConfig& c) {
  PhysicsSetup& ph = c.physics;
  auto tables = top.tables("pairwise");
  Strengths st{ph.mp.pairwise};
  std::vector<PairEntry> strength, tension, angle;
  for (auto& t : tables) {
    const auto names = t.strings("between");
    if (names.size() != 2) t.fail("between", "expected two names (phases or wall groups)");
    Party a = party(t, c, names[0]), b = party(t, c, names[1]);
    if (a.wall || (!b.wall && b.index < a.index)) std::swap(a, b);  // (phase, wall) or (lower, higher phase)
    if (a.wall) t.fail("between", "at least one of the two must be a phase (walls do not move)");
    for (const auto& e : {strength, tension, angle})
      for (const auto& o : e)
        if (o.a.wall == a.wall && o.a.index == a.index && o.b.wall == b.wall && o.b.index == b.index)
          t.fail("between", "the pair (" + a.name + ", " + b.name + ") is given twice (first at " + o.t->where() + ")");
    const int given = t.has("strength") + t.has("surface_tension") + t.has("contact_angle");
    if (given != 1) t.fail_table("give exactly one of strength, surface_tension or contact_angle");
    PairEntry e{&t, a, b};
    if (t.has("strength")) {
      strength.push_back(e);
    } else if (t.has("surface_tension")) {
      if (b.wall) t.fail("surface_tension", "is a property of two phases; for a wall give contact_angle");
      tension.push_back(e);
    } else {
      if (!b.wall) t.fail("contact_angle", "needs a phase and a wall group");
      angle.push_back(e);
    }
  }
  const double K = PairwiseCalibration::K(ph.dim, ph.dp, ph.h);
  for (auto& e : strength) {
    st.set(e.a, e.b, e.t->number("strength"));
    e.t->finish();
  }
  // sigma_ab = K (s_aa + s_bb - 2 s_ab)/2; a phase against vacuum (both names equal): sigma = K s_aa / 2.
  for (auto& e : tension) {
    TomlTable& t = *e.t;
    const double sigma = t.number("surface_tension");
    require(sigma >= 0, t, "surface_tension", "must be >= 0");
    if (e.a.index == e.b.index) {
      st.set(e.a, e.a, 2 * sigma / K);
    } else {
      for (const Party& p : {e.a, e.b})
        if (!st.is_set(p, p))
          t.fail("surface_tension",
                 "needs the strength of (" + p.name + ", " + p.name + ") from a [[pairwise]] entry with 'strength'");
      st.set(e.a, e.b, 0.5 * (st.get(e.a, e.a) + st.get(e.b, e.b)) - sigma / K);
    }
    t.finish();
  }
  for (auto& e : angle) {
    TomlTable& t = *e.t;
    const double deg = t.number("contact_angle");
    require(deg >= 0 && deg <= 180, t, "contact_angle", "must be in [0, 180] degrees");
    // the fluid on the other side of the contact line: 'against', the other phase, or vacuum
    std::optional<Party> n;
    if (t.has("against")) {
      n = party(t, c, t.string("against"));
      if (n->wall || n->index == e.a.index) t.fail("against", "must be another phase");
    } else if (ph.phases.size() == 2) {
      n = Party{false, 1 - e.a.index, ph.phases[1 - e.a.index].name};
    } else if (ph.phases.size() > 2) {
      t.fail_table("with more than two phases, name the other fluid at the contact line with 'against'");
    }
    if (!st.is_set(e.a, e.a))
      t.fail("contact_angle", "needs the strength of (" + e.a.name + ", " + e.a.name + ") given with 'strength'");
    double s_nn = 0, s_wn = 0, s_nb = 0;
    if (n) {
      if (!st.is_set(*n, *n) || !st.is_set(e.a, *n))
        t.fail("contact_angle", "needs the strengths of (" + n->name + ", " + n->name + ") and (" + e.a.name + ", " +
                                    n->name + ") first");
      s_nn = st.get(*n, *n);
      s_wn = st.get(e.a, *n);
      s_nb = st.get(*n, e.b);  // 0 unless given
    }
    const double theta = deg * 3.14159265358979323846 / 180.0;
    st.set(e.a, e.b, PairwiseCalibration::wall_strength(theta, st.get(e.a, e.a), s_nn, s_wn, s_nb));
    t.finish();
  }
  ph.mp.pairwise.on = !tables.empty();
}

}  // namespace

void read_multiphase_physics(TomlTable& pt, CaseConfig& c) {
  PhysicsSetup& ph = c.physics;
  const std::string vm = pt.string_or("viscosity_mean", "arithmetic");
  require(vm == "arithmetic" || vm == "harmonic", pt, "viscosity_mean", "must be \"arithmetic\" or \"harmonic\"");
  ph.mp.viscosity_mean = vm == "harmonic" ? ViscosityMean::harmonic : ViscosityMean::arithmetic;
  if (pt.has("pressure_gradient")) {
    const auto g = pt.numbers("pressure_gradient", static_cast<size_t>(ph.dim));
    for (int d = 0; d < ph.dim; ++d) ph.mp.pressure_gradient[d] = g[d];
  }
  ph.mp.hydrostatic_start = pt.boolean_or("hydrostatic_start", false);
  if (ph.mp.hydrostatic_start) {
    int axes = 0;
    for (int d = 0; d < ph.dim; ++d) axes += ph.gravity[d] != 0;
    if (axes != 1) pt.fail("hydrostatic_start", "needs a gravity along exactly one axis");
  }
}

void read_multiphase_sections(TomlTable& top, CaseConfig& c) {
  PhysicsSetup& ph = c.physics;
  if (top.has("pairwise")) read_pairwise(top, c);

  if (top.has("shifting")) {
    auto t = top.table("shifting");
    ShiftingSetup& s = ph.mp.shifting;
    const bool on = t.boolean_or("enabled", true);
    s.coefficient = t.number_or("coefficient", 2.0);
    require(s.coefficient > 0, t, "coefficient", "must be > 0 (turn shifting off with enabled = false)");
    if (!on) s.coefficient = 0;
    s.surface_threshold = t.number_or("surface_threshold", 0.75 * ph.dim);
    require(s.surface_threshold > 0 && s.surface_threshold < ph.dim, t, "surface_threshold",
            "must lie in (0, dimension): div r is the dimension in the bulk");
    s.free_surface = t.boolean_or("free_surface", true);
    s.interface = t.boolean_or("interface", true);
    t.finish();
  }

  if (top.has("smoothing_length")) {
    auto t = top.table("smoothing_length");
    VariableHSetup& v = ph.mp.variable_h;
    v.on = t.boolean_or("adaptive", false);
    v.k = t.number_or("k", 1.0);
    require(v.k > 0, t, "k", "must be > 0");
    v.eps = t.number_or("eps", 0.5);
    require(v.eps >= 0 && v.eps <= 1, t, "eps", "must be in [0, 1]");
    v.lambda_min = t.number_or("lambda_min", 0.75);
    require(v.lambda_min > 0 && v.lambda_min <= 1, t, "lambda_min", "must be in (0, 1]");
    v.lambda_max = t.number_or("lambda_max", 1.5);
    require(v.lambda_max >= 1 && v.lambda_max <= 3, t, "lambda_max", "must be in [1, 3] (it sizes the search cells)");
    if (v.lambda_min * ph.h < 0.5 * ph.dp) t.fail("lambda_min", "lambda_min h must be at least 0.5 dp");
    const std::string pilot = t.string_or("pilot", "number");
    require(pilot == "number" || pilot == "mass", t, "pilot", "must be \"number\" or \"mass\"");
    v.pilot = pilot == "mass" ? PilotDensity::mass : PilotDensity::number;
    t.finish();
  }
}

}  // namespace porosph
