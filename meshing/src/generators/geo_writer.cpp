#include "generators/geo_writer.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace porosph::meshing::gen {

const char* const kSideNames[3][2] = {{"left", "right"}, {"bottom", "top"}, {"front", "back"}};

namespace {

// A grain and its periodic images that reach into the box.
std::vector<Grain> images(const Pack& p, const Grain& g) {
  std::vector<Grain> out;
  const int range[3] = {p.periodic[0] ? 1 : 0, p.periodic[1] ? 1 : 0, p.dim == 3 && p.periodic[2] ? 1 : 0};
  for (int k = -range[2]; k <= range[2]; ++k)
    for (int j = -range[1]; j <= range[1]; ++j)
      for (int i = -range[0]; i <= range[0]; ++i) {
        Grain h = g;
        const int shift[3] = {i, j, k};
        double d2 = 0;  // from the box to the centre
        for (int d = 0; d < p.dim; ++d) {
          h.c[d] += shift[d] * (p.max[d] - p.min[d]);
          const double outside = std::max({p.min[d] - h.c[d], 0.0, h.c[d] - p.max[d]});
          d2 += outside * outside;
        }
        if (d2 < h.r * h.r) out.push_back(h);
      }
  return out;
}

}  // namespace

std::string geo_text(const Pack& p, const GeoOptions& o) {
  std::ostringstream s;
  s.precision(17);
  const bool two = p.dim == 2;
  const char* entity = two ? "Curve" : "Surface";
  const char* region = two ? "Surface" : "Volume";
  double extent = 0;
  for (int d = 0; d < p.dim; ++d) extent = std::max(extent, p.max[d] - p.min[d]);

  s << "// Written by porosph-mesh";
  if (!o.command.empty()) s << ": " << o.command;
  s << "\n";
  for (const auto& line : p.description) s << "// " << line << "\n";
  s << "// Physical groups: " << region << " \"fluid\" (the pore space), " << entity
    << " \"grains\" (grain surfaces),\n"
    << "// " << entity << "s \"left\"/\"right\" (x), \"bottom\"/\"top\" (y)" << (two ? "" : ", \"front\"/\"back\" (z)")
    << " (box sides).\n"
    << "SetFactory(\"OpenCASCADE\");\n";
  if (o.mesh_size > 0)
    s << "DefineConstant[ lc = {" << o.mesh_size << ", Name \"mesh size\"} ];\nMesh.MeshSizeMax = lc;\n";
  s << "\n";
  if (two)
    s << "Rectangle(1) = {" << p.min[0] << ", " << p.min[1] << ", 0, " << p.max[0] - p.min[0] << ", "
      << p.max[1] - p.min[1] << "};\n";
  else
    s << "Box(1) = {" << p.min[0] << ", " << p.min[1] << ", " << p.min[2] << ", " << p.max[0] - p.min[0] << ", "
      << p.max[1] - p.min[1] << ", " << p.max[2] - p.min[2] << "};\n";
  int tag = 2;
  for (const Grain& g : p.grains)
    for (const Grain& h : images(p, g)) {
      if (two)
        s << "Disk(" << tag++ << ") = {" << h.c[0] << ", " << h.c[1] << ", 0, " << h.r << "};\n";
      else
        s << "Sphere(" << tag++ << ") = {" << h.c[0] << ", " << h.c[1] << ", " << h.c[2] << ", " << h.r << "};\n";
    }
  if (tag > 2)
    s << "fluid() = BooleanDifference{ " << region << "{1}; Delete; }{ " << region << "{2:" << tag - 1
      << "}; Delete; };\n";
  else
    s << "fluid() = {1};\n";
  s << "Physical " << region << "(\"fluid\") = {fluid()};\n\n";

  // OpenCASCADE pads bounding boxes by its tolerance (1e-7, absolute): the selection margin exceeds it.
  s << "eps = " << 1e-6 * extent + 5e-7 << ";\n";
  s << "lo[] = {" << p.min[0] << ", " << p.min[1] << ", " << p.min[2] << "};\n";
  s << "hi[] = {" << p.max[0] << ", " << p.max[1] << ", " << p.max[2] << "};\n";
  s << "sides() = {};\n";
  for (int d = 0; d < p.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      const std::string name = kSideNames[d][side];
      // The box of the side: the whole box, flattened onto the side's plane.
      std::string box;
      for (int e = 0; e < 2; ++e)
        for (int k = 0; k < 3; ++k) {
          const std::string at = (side ? "hi" : "lo") + std::string("[") + std::to_string(d) + "]";
          const std::string bound = k == d ? at : std::string(e ? "hi" : "lo") + "[" + std::to_string(k) + "]";
          box += (e || k ? ", " : "") + bound + (e ? " + eps" : " - eps");
        }
      s << name << "() = " << entity << " In BoundingBox{" << box << "};\n";
      s << "Physical " << entity << "(\"" << name << "\") = {" << name << "()};\n";
      s << "sides() += {" << name << "()};\n";
    }
  s << "grains() = Abs(Boundary{ " << region << "{fluid()}; });\n"
    << "grains() -= {sides()};\n"
    << "If (#grains() > 0)\n  Physical " << entity << "(\"grains\") = {grains()};\nEndIf\n";

  // Periodicity: each piece of a low side is matched to the piece of the high side whose bounding box
  // is the same once translated across the box.
  for (int d = 0; d < p.dim; ++d) {
    if (!p.periodic[d]) continue;
    const std::string low = kSideNames[d][0], high = kSideNames[d][1];
    const double len = p.max[d] - p.min[d];
    double t[3] = {0, 0, 0};
    t[d] = len;
    s << "\n// Periodic along "
      << "xyz"[d] << "\n"
      << "For i In {0 : #" << low << "() - 1}\n"
      << "  a() = BoundingBox " << entity << "{ " << low << "(i) };\n"
      << "  For j In {0 : #" << high << "() - 1}\n"
      << "    b() = BoundingBox " << entity << "{ " << high << "(j) };\n"
      << "    same = 1;\n"
      << "    For k In {0 : 2}\n"
      << "      If (k != " << d << " && (Fabs(a(k) - b(k)) > eps || Fabs(a(k + 3) - b(k + 3)) > eps))\n"
      << "        same = 0;\n"
      << "      EndIf\n"
      << "    EndFor\n"
      << "    If (same)\n"
      << "      Periodic " << entity << "{ " << high << "(j) } = { " << low << "(i) } Translate{ " << t[0] << ", "
      << t[1] << ", " << t[2] << " };\n"
      << "    EndIf\n"
      << "  EndFor\n"
      << "EndFor\n";
  }
  return s.str();
}

}  // namespace porosph::meshing::gen
