#include "io/particle_io.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "io/io_error.hpp"
#include "physics/eos.hpp"
#include "sph/make_species_params.hpp"

namespace porosph {

VtuData particles_to_vtu(const ParticleSet& ps, const PhysicsSetup& setup) {
  const size_t n = ps.size();
  VtuData out;
  out.points.resize(3 * n);
  std::vector<double> vel(3 * n), rho(n), p(n), mass(n);
  std::vector<int32_t> phase(n), kind(n), group(n);
  std::vector<uint32_t> id(n);
  const double B = setup.use_shared_B ? setup.shared_B() : 0.0;
  std::vector<TaitEos<double>> eos;
  for (const auto& ph : setup.phases)
    eos.push_back(TaitEos<double>::make(ph.rho0, ph.c0, ph.gamma, B, setup.background_pressure));
  const size_t ns = std::min(setup.transport.species.size(), ps.conc.size());
  const MiscibleLaw<double> law = make_species_params<double>(setup).miscible;
  for (size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      out.points[3 * i + d] = d < ps.dim ? ps.pos[d][i] : 0.0;
      vel[3 * i + d] = d < ps.dim ? ps.vel[d][i] : 0.0;
    }
    rho[i] = ps.rho[i];
    mass[i] = ps.mass[i];
    const uint32_t t = ps.tag[i];
    phase[i] = static_cast<int32_t>(Tag::phase(t));
    kind[i] = static_cast<int32_t>(Tag::kind(t));
    group[i] = static_cast<int32_t>(Tag::group(t));
    if (phase[i] < static_cast<int32_t>(eos.size())) {
      const TaitEos<double>& e = eos[phase[i]];
      p[i] = e.pressure(rho[i]);
      if (law.species && kind[i] == 0) {  // miscible fluid: about its own reference density
        double ci[kMaxSpecies] = {};
        for (size_t k = 0; k < ns; ++k) ci[k] = ps.conc[k][i];
        p[i] = e.pressure(rho[i], mixed_reference_density(law, e.rho0, ci));
      }
    } else {
      p[i] = 0.0;
    }
    id[i] = ps.id[i];
  }
  out.arrays.push_back(make_vtu_array("velocity", 3, vel));
  out.arrays.push_back(make_vtu_array("density", 1, rho));
  out.arrays.push_back(make_vtu_array("pressure", 1, p));
  out.arrays.push_back(make_vtu_array("mass", 1, mass));
  out.arrays.push_back(make_vtu_array("phase", 1, phase));
  out.arrays.push_back(make_vtu_array("kind", 1, kind));
  out.arrays.push_back(make_vtu_array("group", 1, group));
  out.arrays.push_back(make_vtu_array("id", 1, id));
  if (ps.h.size() == n) out.arrays.push_back(make_vtu_array("smoothing_length", 1, ps.h));
  for (size_t k = 0; k < ns; ++k)
    out.arrays.push_back(make_vtu_array("C." + setup.transport.species[k].name, 1, ps.conc[k]));
  return out;
}

namespace {

VtuData read_csv(const std::filesystem::path& path) {
  const std::string fname = path.string();
  std::ifstream in(path);
  if (!in) throw IoError(fname + ": cannot open particle file");
  std::string line;
  if (!std::getline(in, line)) throw IoError(fname + ": empty particle file (expected a header x,y[,z],...)");
  std::vector<std::string> cols;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) {
      while (!c.empty() && (c.back() == ' ' || c.back() == '\r')) c.pop_back();
      while (!c.empty() && c.front() == ' ') c.erase(c.begin());
      cols.push_back(c);
    }
  }
  std::map<std::string, size_t> at;
  for (size_t i = 0; i < cols.size(); ++i) at[cols[i]] = i;
  if (!at.count("x") || !at.count("y"))
    throw IoError(fname + ": the CSV header must name columns x and y (got '" + line + "')");
  std::vector<double> vel;
  const bool has_v = at.count("vx") && at.count("vy");
  VtuData out;
  size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        size_t used = 0;
        v.push_back(std::stod(cell, &used));
      } catch (const std::exception&) {
        throw IoError(fname + ":" + std::to_string(lineno) + ": '" + cell + "' is not a number");
      }
    }
    if (v.size() != cols.size())
      throw IoError(fname + ":" + std::to_string(lineno) + ": expected " + std::to_string(cols.size()) +
                    " values, got " + std::to_string(v.size()));
    out.points.push_back(v[at["x"]]);
    out.points.push_back(v[at["y"]]);
    out.points.push_back(at.count("z") ? v[at["z"]] : 0.0);
    if (has_v) {
      vel.push_back(v[at["vx"]]);
      vel.push_back(v[at["vy"]]);
      vel.push_back(at.count("vz") ? v[at["vz"]] : 0.0);
    }
  }
  if (has_v) out.arrays.push_back(make_vtu_array("velocity", 3, vel));
  return out;
}

}  // namespace

VtuData read_particle_file(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".vtu") return read_vtu(path);
  if (ext == ".csv") return read_csv(path);
  throw IoError(path.string() + ": unknown particle file type '" + ext + "' (expected .vtu or .csv)");
}

}  // namespace porosph
