#include "field_recipes.hpp"

#include <algorithm>
#include <set>

#include "sph_to_foam.hpp"

namespace porosph::foam {

namespace {
constexpr const char* kNone = "[0 0 0 0 0 0 0]";
constexpr const char* kConcentration = "[1 -3 0 0 0 0 0]";

const VtuArray& require_array(const VtuData& d, const std::string& name, const std::string& field) {
  const VtuArray* a = d.find(name);
  if (!a) throw InputError("field " + field + " needs the point array '" + name + "', which the SPH file lacks");
  if (a->components != 1 && a->components != 3)
    throw InputError("point array '" + name + "' has " + std::to_string(a->components) +
                     " components; fields are scalars or 3-vectors");
  return *a;
}

std::string species_of(const std::string& array) {
  if (array.rfind("C.", 0) == 0 || array.rfind("C_", 0) == 0) return array.substr(2);
  return array;
}

std::string available(const VtuData& d) {
  std::string s;
  for (const auto& a : d.arrays) s += (s.empty() ? "" : ", ") + a.name;
  return s;
}
}  // namespace

bool is_reserved_name(const std::string& name) {
  return name == "C" || name == "Cx" || name == "Cy" || name == "Cz" || name == "V";
}

bool is_solver_array(const std::string& name) {
  static const std::set<std::string> known{"velocity", "density", "pressure", "mass", "phase", "kind", "group", "id"};
  return known.count(name) > 0;
}

std::vector<FieldRecipe> resolve_fields(const std::vector<std::string>& requested, const VtuData& data,
                                        const std::vector<std::string>& phases, bool kinematic,
                                        std::vector<std::string>& warnings) {
  std::vector<std::string> items = requested;
  const bool defaults = items.empty();
  if (defaults) {
    items = {"U", "p", "rho", "alpha"};
    for (const auto& a : data.arrays)
      if (!is_solver_array(a.name) && a.components == 1) {
        if (species_of(a.name) == "C" || a.name == "C") {
          warnings.push_back("point array '" + a.name +
                             "' skipped: the field name C is OpenFOAM's cell centres (map it "
                             "with --fields NAME=" +
                             a.name + ")");
          continue;
        }
        items.push_back(a.name);
      }
  }

  std::vector<FieldRecipe> out;
  auto add = [&](FieldRecipe r) {
    if (r.name == "C")
      throw InputError(
          "field name C is reserved: OpenFOAM's writeCellCentres writes the cell centres as C; choose "
          "another name (NAME=ARRAY)");
    for (const auto& o : out)
      if (o.name == r.name) throw InputError("field " + r.name + " is asked for twice");
    out.push_back(std::move(r));
  };
  for (const std::string& item : items) {
    FieldRecipe r;
    const size_t eq = item.find('=');
    if (eq != std::string::npos) {
      r.name = item.substr(0, eq);
      r.array = item.substr(eq + 1);
      if (r.name.empty() || r.array.empty()) throw InputError("field mapping '" + item + "' must be NAME=ARRAY");
      r.components = require_array(data, r.array, r.name).components;
      r.dimensions = kNone;
      r.note = "point array '" + r.array + "'";
      add(r);
    } else if (item == "U") {
      r.name = "U";
      r.source = FieldRecipe::Source::velocity;
      r.components = 3;
      r.dimensions = "[0 1 -1 0 0 0 0]";
      r.note = "velocity [m/s]";
      require_array(data, "velocity", "U");
      add(r);
    } else if (item == "p") {
      r.name = "p";
      r.source = FieldRecipe::Source::pressure;
      r.dimensions = kinematic ? "[0 2 -2 0 0 0 0]" : "[1 -1 -2 0 0 0 0]";
      r.note = kinematic ? "kinematic pressure p/rho_ref [m^2/s^2], as incompressible solvers use"
                         : "dynamic pressure p [Pa] (not kinematic)";
      require_array(data, "pressure", "p");
      add(r);
    } else if (item == "rho") {
      r.name = "rho";
      r.source = FieldRecipe::Source::density;
      r.dimensions = "[1 -3 0 0 0 0 0]";
      r.note = "density [kg/m^3]";
      require_array(data, "density", "rho");
      add(r);
    } else if (item == "alpha" || item.rfind("alpha.", 0) == 0) {
      for (size_t k = 0; k < phases.size(); ++k) {
        if (item != "alpha" && item != "alpha." + phases[k]) continue;
        FieldRecipe a;
        a.name = "alpha." + phases[k];
        a.source = FieldRecipe::Source::phase_fraction;
        a.phase = static_cast<int>(k);
        a.dimensions = kNone;
        a.note = "volume fraction of phase " + phases[k] + " (index " + std::to_string(k) + ")";
        add(a);
      }
      if (item != "alpha" && (out.empty() || out.back().name != item)) {
        std::string names;
        for (const auto& p : phases) names += (names.empty() ? "" : ", ") + p;
        throw InputError("field " + item + ": no such phase (phases: " + names + ")");
      }
    } else if (item == "sphSupport") {
      r.name = item;
      r.source = FieldRecipe::Source::support;
      r.dimensions = kNone;
      r.note = "SPH support sum_j V_j W_j at the cell centre (1 inside the fluid)";
      add(r);
    } else if (item == "sphCellCentres") {
      r.name = item;
      r.source = FieldRecipe::Source::centres;
      r.components = 3;
      r.dimensions = "[0 1 0 0 0 0 0]";
      r.note = "cell centres computed by sphToFoam (OpenFOAM's face/cell decomposition) [m]";
      add(r);
    } else {
      // A species: its array under C.<name>, C_<name> or <name>.
      if (is_reserved_name(item)) {
        r.name = item;
        add(r);  // refused, with the reason
      }
      std::string array;
      for (const std::string& cand : {"C." + item, "C_" + item, item})
        if (data.find(cand)) {
          array = cand;
          break;
        }
      if (array.empty())
        throw InputError("field " + item +
                         ": not U, p, rho, alpha[.<phase>], sphSupport, sphCellCentres, and no point array '" + item +
                         "' (arrays in the file: " + available(data) + ")");
      r.name = species_of(item);
      r.array = array;
      r.components = require_array(data, array, r.name).components;
      r.dimensions = kConcentration;
      r.note = "species " + r.name + " from point array '" + array + "' [kg/m^3]";
      add(r);
    }
  }
  return out;
}

}  // namespace porosph::foam
