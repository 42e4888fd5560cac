#include "case/species_reader.hpp"

#include <cctype>
#include <cmath>

#include "physics/reactions.hpp"

namespace porosph {
namespace {

void check(bool ok, TomlTable& t, const std::string& key, const std::string& message) {
  if (!ok) t.fail(key, message);
}

// Species and probe names become array names and file names: letters, digits and '_', a letter first.
bool plain_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') return false;
  return true;
}

int species_index(TomlTable& t, const std::string& key, const std::string& name, const TransportSetup& tr) {
  for (size_t k = 0; k < tr.species.size(); ++k)
    if (tr.species[k].name == name) return static_cast<int>(k);
  t.fail(key, "no species named '" + name + "' (see [[species]])");
}

int phase_of(TomlTable& t, const std::string& key, const CaseConfig& c) {
  for (size_t p = 0; p < c.physics.phases.size(); ++p)
    if (c.physics.phases[p].name == key) return static_cast<int>(p);
  t.fail(key, "no phase named '" + key + "' (see [[phases]])");
}

// D = number (every phase) or { phase = number, ... } (phases not named: 0).
std::vector<double> read_diffusivity(TomlTable& st, const CaseConfig& c) {
  std::vector<double> D(c.physics.phases.size(), 0.0);
  if (!st.has("D")) return D;
  if (!st.is_table("D")) {
    const double d = st.number("D");
    check(d >= 0, st, "D", "must be >= 0");
    D.assign(D.size(), d);
    return D;
  }
  auto dt = st.table("D");
  for (const auto& k : dt.keys()) {
    const double d = dt.number(k);
    check(d >= 0, dt, k, "must be >= 0");
    D[phase_of(dt, k, c)] = d;
  }
  dt.finish();
  return D;
}

// Parents form chains: each named, decaying, feeding one daughter, and never a loop.
void check_chains(std::vector<TomlTable>& tables, const TransportSetup& tr) {
  for (size_t s = 0; s < tr.species.size(); ++s) {
    const int p = tr.species[s].parent;
    if (p < 0) continue;
    if (p == static_cast<int>(s)) tables[s].fail("parent", "a species cannot be its own parent");
    if (!(tr.species[p].lambda > 0))
      tables[s].fail("parent", "parent '" + tr.species[p].name + "' does not decay (give it lambda or half_life)");
    for (size_t o = 0; o < s; ++o)
      if (tr.species[o].parent == p)
        tables[s].fail("parent", "'" + tr.species[p].name + "' is already the parent of '" + tr.species[o].name +
                                     "' (branching decay is not supported)");
    int hop = p, steps = 0;
    while (hop >= 0 && steps++ <= static_cast<int>(tr.species.size())) hop = tr.species[hop].parent;
    if (hop >= 0) tables[s].fail("parent", "the decay chain through '" + tr.species[s].name + "' is a loop");
  }
}

}  // namespace

void read_species(TomlTable& top, CaseConfig& c) {
  TransportSetup& tr = c.physics.transport;
  if (!top.has("species")) {
    if (top.has("reactions")) top.fail("reactions", "reactions need [[species]]");
    return;
  }
  auto tables = top.tables("species");
  if (tables.size() > static_cast<size_t>(kMaxSpecies))
    top.fail("species", "at most " + std::to_string(kMaxSpecies) + " species");
  std::vector<std::string> parents;
  for (auto& st : tables) {
    SpeciesSetup sp;
    sp.name = st.string("name");
    check(plain_name(sp.name), st, "name", "use letters, digits and '_', starting with a letter");
    for (const auto& o : tr.species)
      if (o.name == sp.name) st.fail("name", "species '" + sp.name + "' is defined twice");
    sp.D = read_diffusivity(st, c);
    if (st.has("lambda") && st.has("half_life")) st.fail("half_life", "give lambda or half_life, not both");
    sp.lambda = st.number_or("lambda", 0.0);
    check(sp.lambda >= 0, st, "lambda", "must be >= 0 [1/s]");
    if (st.has("half_life")) {
      const double th = st.number("half_life");
      check(th > 0, st, "half_life", "must be > 0 [s]");
      sp.lambda = decay_constant_from_half_life(th);
    }
    parents.push_back(st.string_or("parent", ""));
    sp.density = st.number_or("density", 0.0);
    check(sp.density >= 0, st, "density", "must be > 0 (a miscible fluid's reference density) or absent");
    sp.reference = st.number_or("reference_concentration", 1.0);
    check(sp.reference > 0, st, "reference_concentration", "must be > 0");
    if (st.has("reference_concentration") && !(sp.density > 0))
      st.fail("reference_concentration", "only means something with density (miscibility)");
    tr.species.push_back(sp);
  }
  for (size_t s = 0; s < tables.size(); ++s) {
    if (!parents[s].empty()) tr.species[s].parent = species_index(tables[s], "parent", parents[s], tr);
    tables[s].finish();
  }
  check_chains(tables, tr);

  if (!top.has("reactions")) return;
  for (auto& rt : top.tables("reactions")) {
    ReactionSetup r;
    for (const auto& name : rt.strings("reactants")) r.reactants.push_back(species_index(rt, "reactants", name, tr));
    check(r.reactants.size() == 1 || r.reactants.size() == 2, rt, "reactants",
          "give one (first order) or two (bimolecular) species");
    check(r.reactants.size() == 1 || r.reactants[0] != r.reactants[1], rt, "reactants",
          "the two reactants must differ (2A -> ... is not supported)");
    if (rt.has("products"))
      for (const auto& name : rt.strings("products")) {
        const int p = species_index(rt, "products", name, tr);
        for (int q : r.products) check(q != p, rt, "products", "'" + name + "' is listed twice");
        r.products.push_back(p);
      }
    r.k = rt.number("rate");
    check(r.k >= 0, rt, "rate", "must be >= 0 (1/s, or m^3/(amount s) when bimolecular)");
    rt.finish();
    tr.reactions.push_back(r);
  }
  if (tr.all_reactions().size() > static_cast<size_t>(kMaxReactions))
    top.fail("reactions", "at most " + std::to_string(kMaxReactions) + " reactions, decays included");
}

std::vector<double> read_concentration(TomlTable& region, const CaseConfig& c, uint32_t* named) {
  const TransportSetup& tr = c.physics.transport;
  std::vector<double> out(tr.species.size(), 0.0);
  if (named) *named = 0;
  if (!region.has("concentration")) return out;
  if (!tr.active()) region.fail("concentration", "the case has no [[species]]");
  auto ct = region.table("concentration");
  double fraction = 0;  // volume taken by miscible fluids
  for (const auto& k : ct.keys()) {
    const int s = species_index(ct, k, k, tr);
    out[s] = ct.number(k);
    check(out[s] >= 0, ct, k, "must be >= 0");
    if (named) *named |= 1u << s;
    const SpeciesSetup& sp = tr.species[s];
    if (sp.density > 0) {
      fraction += out[s] / sp.reference;
      check(fraction <= 1 + 1e-12, ct, k,
            "miscible species fill at most the whole particle: sum of C / reference_concentration must be <= 1");
    }
  }
  ct.finish();
  return out;
}

void read_line_probes(TomlTable& output, CaseConfig& c) {
  if (!output.has("line")) return;
  const int dim = c.physics.dim;
  for (auto& lt : output.tables("line")) {
    LineProbe p;
    p.name = lt.string("name");
    check(plain_name(p.name), lt, "name", "use letters, digits and '_', starting with a letter");
    for (const auto& o : c.lines)
      if (o.name == p.name) lt.fail("name", "line '" + p.name + "' is defined twice");
    const auto from = lt.numbers("from", static_cast<size_t>(dim));
    const auto to = lt.numbers("to", static_cast<size_t>(dim));
    double len2 = 0;
    for (int d = 0; d < dim; ++d) {
      p.from[d] = from[d];
      p.to[d] = to[d];
      len2 += (to[d] - from[d]) * (to[d] - from[d]);
    }
    check(len2 > 0, lt, "to", "must differ from 'from'");
    p.points = lt.integer_or("points", 101);
    check(p.points >= 2, lt, "points", "must be >= 2");
    lt.finish();
    c.lines.push_back(p);
  }
}

}  // namespace porosph
