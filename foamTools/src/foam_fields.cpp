#include "foam_fields.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>

namespace porosph::foam {

namespace {
std::string header(const std::string& cls, const std::string& location, const std::string& object) {
  return "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " + cls + ";\n    location    \"" +
         location + "\";\n    object      " + object + ";\n}\n";
}
}  // namespace

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  if (r.ec != std::errc()) throw std::runtime_error("cannot format a number");
  return std::string(buf, r.ptr);
}

std::string time_name(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", t);
  return buf;
}

bool is_constraint_patch(const std::string& type) {
  return type == "empty" || type == "cyclic" || type == "cyclicAMI" || type == "cyclicSlip" || type == "symmetry" ||
         type == "symmetryPlane" || type == "wedge";
}

std::string vol_field_text(const CellField& f, const PolyMesh& mesh, const std::string& tname) {
  if (f.components != 1 && f.components != 3) throw std::invalid_argument("fields are scalars or vectors");
  if (f.values.size() != mesh.n_cells * static_cast<size_t>(f.components))
    throw std::invalid_argument("field " + f.name + " has the wrong number of values");
  const bool vec = f.components == 3;
  std::string s = header(vec ? "volVectorField" : "volScalarField", tname, f.name);
  s += "// " + f.note + "\n\ndimensions      " + f.dimensions + ";\n\n";
  s += "internalField   nonuniform List<" + std::string(vec ? "vector" : "scalar") + "> \n" +
       std::to_string(mesh.n_cells) + "\n(\n";
  s.reserve(s.size() + f.values.size() * 24);
  for (size_t c = 0; c < mesh.n_cells; ++c) {
    if (vec) {
      s += '(';
      s += format_number(f.values[3 * c]) + ' ' + format_number(f.values[3 * c + 1]) + ' ' +
           format_number(f.values[3 * c + 2]);
      s += ")\n";
    } else {
      s += format_number(f.values[c]) + '\n';
    }
  }
  s += ")\n;\n\nboundaryField\n{\n";
  for (const Patch& p : mesh.patches) {
    std::string type;
    if (is_constraint_patch(p.type))
      type = p.type;
    else if (p.type == "wall" && vec)
      type = "noSlip";
    else
      type = "zeroGradient";
    s += "    " + p.name + "\n    {\n        type            " + type + ";\n    }\n";
  }
  s += "}\n";
  return s;
}

std::string uniform_time_text(double time, const std::string& tname, long index) {
  return header("dictionary", tname + "/uniform", "time") + "\nvalue           " + format_number(time) +
         ";\nname            \"" + tname + "\";\nindex           " + std::to_string(index) + ";\n";
}

}  // namespace porosph::foam
