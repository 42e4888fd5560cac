// case.toml -> CaseConfig. Every key is checked: unknown keys, wrong types and impossible values are
// refused here, before any particle is made. The schema is documented in docs/case-file.md.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "case/case_config.hpp"
#include "case/multiphase_reader.hpp"
#include "case/species_reader.hpp"
#include "case/toml_table.hpp"
#include "core/particle_tag.hpp"

namespace porosph {
namespace {

// TOML files are UTF-8. toml11 (Debian's 3.7) reads past the end of its buffer on a malformed multi-byte
// sequence inside a string (the fuzzer's input was the three bytes ' 0xD9 '), so the bytes are checked
// here first. Returns the 1-based line of the first bad sequence, or 0.
size_t first_bad_utf8_line(const std::string& s) {
  size_t line = 1;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n') ++line;
    size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || (len == 2 && c < 0xC2) || (len == 4 && c > 0xF4) || i + len > s.size()) return line;
    for (size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return line;
    i += len;
  }
  return 0;
}

int axis_index(TomlTable& t, const std::string& key, const std::string& name, int dim) {
  static const std::map<std::string, int> axes{{"x", 0}, {"y", 1}, {"z", 2}};
  const auto it = axes.find(name);
  if (it == axes.end() || it->second >= dim)
    t.fail(key, "'" + name + "' is not an axis of a " + std::to_string(dim) + "D case (use x, y" +
                    (dim == 3 ? ", z" : "") + ")");
  return it->second;
}

void read_vector(TomlTable& t, const std::string& key, int dim, double out[3]) {
  const auto v = t.numbers(key, static_cast<size_t>(dim));
  for (int d = 0; d < dim; ++d) out[d] = v[d];
}

void require(bool ok, TomlTable& t, const std::string& key, const std::string& message) {
  if (!ok) t.fail(key, message);
}

// A region's shape: exactly one of box / sphere / plate / file.
Shape read_shape(TomlTable& t, const CaseConfig& c, bool allow_plate, int wall_layers_hint) {
  const int dim = c.physics.dim;
  const char* keys[] = {"box", "sphere", "plate", "file"};
  int given = 0;
  for (const char* k : keys) given += t.has(k);
  if (given != 1)
    t.fail_table(std::string("give exactly one of box, sphere") + (allow_plate ? ", plate" : "") + " or file");
  Shape s;
  if (t.has("box")) {
    auto b = t.table("box");
    read_vector(b, "min", dim, s.min);
    read_vector(b, "max", dim, s.max);
    for (int d = 0; d < dim; ++d)
      if (!(s.max[d] > s.min[d])) b.fail("max", "every component of max must exceed min");
    b.finish();
  } else if (t.has("sphere")) {
    s.type = Shape::Type::sphere;
    auto b = t.table("sphere");
    read_vector(b, "centre", dim, s.centre);
    s.radius = b.number("radius");
    require(s.radius > 0, b, "radius", "must be > 0");
    b.finish();
  } else if (t.has("plate")) {
    if (!allow_plate) t.fail("plate", "a plate is a wall shape");
    // A plate is a slab of wall layers on one side of a plane, spanning the domain along the other axes.
    auto b = t.table("plate");
    const int ax = axis_index(b, "axis", b.string("axis"), dim);
    const double at = b.number("at");
    const std::string side = b.string("side");
    require(side == "below" || side == "above", b, "side", "must be \"below\" or \"above\"");
    b.finish();
    const double thick = wall_layers_hint * c.physics.dp;
    for (int d = 0; d < dim; ++d) {
      s.min[d] = c.physics.domain_min[d];
      s.max[d] = c.physics.domain_max[d];
    }
    s.min[ax] = side == "below" ? at - thick : at;
    s.max[ax] = side == "below" ? at : at + thick;
  } else {
    s.type = Shape::Type::file;
    std::filesystem::path f = t.string("file");
    if (f.is_relative()) f = c.dir / f;
    if (!std::filesystem::exists(f)) t.fail("file", "particle file '" + f.string() + "' does not exist");
    s.file = f;
  }
  return s;
}

int phase_index(TomlTable& t, const CaseConfig& c, const std::string& key) {
  if (!t.has(key)) {
    if (c.physics.phases.size() == 1) return 0;
    t.fail_table("'" + key + "' is required when there are several phases");
  }
  const std::string name = t.string(key);
  for (size_t i = 0; i < c.physics.phases.size(); ++i)
    if (c.physics.phases[i].name == name) return static_cast<int>(i);
  t.fail(key, "no phase named '" + name + "' (see [[phases]])");
}

}  // namespace

namespace {

void apply_override(toml::value& root, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw CaseError("--set '" + text + "': expected section.key=value");
  const std::string path = text.substr(0, eq);
  toml::value parsed;
  try {
    std::istringstream in("v = " + text.substr(eq + 1));
    parsed = toml::parse(in, "--set " + path);
  } catch (const std::exception& e) {
    throw CaseError("--set '" + text + "': the value is not valid TOML:\n" + e.what());
  }
  toml::value* node = &root;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw CaseError("--set '" + text + "': empty key in '" + path + "'");
    if (!node->is_table()) throw CaseError("--set '" + text + "': '" + path.substr(0, start) + "' is not a table");
    if (dot == std::string::npos) {
      (*node)[key] = parsed.as_table().at("v");
      return;
    }
    if (!node->as_table().count(key)) (*node)[key] = toml::table{};
    node = &(*node)[key];
    start = dot + 1;
  }
}

}  // namespace

CaseConfig read_case(const std::filesystem::path& case_path, const std::vector<std::string>& overrides) {
  namespace fs = std::filesystem;
  CaseConfig c;
  c.file = fs::is_directory(case_path) ? case_path / "case.toml" : case_path;
  c.dir = c.file.parent_path().empty() ? fs::path(".") : c.file.parent_path();
  const std::string fname = c.file.string();
  if (!fs::exists(c.file)) throw CaseError(fname + ": case file not found");
  std::string text;
  {
    std::ifstream in(c.file, std::ios::binary);
    if (!in) throw CaseError(fname + ": cannot be opened for reading");
    std::ostringstream buf;
    buf << in.rdbuf();
    text = buf.str();
  }
  if (const size_t line = first_bad_utf8_line(text))
    throw CaseError(fname + ": line " + std::to_string(line) + ": not valid UTF-8 (TOML files are UTF-8 text)");
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, fname);
  } catch (const toml::syntax_error& e) {
    throw CaseError(fname + ": not valid TOML:\n" + e.what());
  } catch (const std::exception& e) {
    throw CaseError(fname + ": cannot be read: " + e.what());
  }
  for (const auto& o : overrides) apply_override(root, o);

  try {
    TomlTable top(root, "", fname);
    PhysicsSetup& ph = c.physics;

    auto cs = top.table("case");
    c.name = cs.string_or("name", c.dir.filename().string());
    ph.dim = cs.integer_or("dimension", 2);
    require(ph.dim == 2 || ph.dim == 3, cs, "dimension", "must be 2 or 3");
    c.device = cs.string_or("device", "cpu");
    require(c.device == "cpu" || c.device == "cuda", cs, "device", "must be \"cpu\" or \"cuda\"");
    c.threads = cs.integer_or("threads", 0);
    require(c.threads >= 0, cs, "threads", "must be >= 0 (0: all cores)");
    cs.finish();

    auto dom = top.table("domain");
    read_vector(dom, "min", ph.dim, ph.domain_min);
    read_vector(dom, "max", ph.dim, ph.domain_max);
    for (int d = 0; d < ph.dim; ++d)
      if (!(ph.domain_max[d] > ph.domain_min[d])) dom.fail("max", "every component of max must exceed min");
    if (dom.has("periodic"))
      for (const auto& a : dom.strings("periodic")) ph.periodic[axis_index(dom, "periodic", a, ph.dim)] = true;
    dom.finish();

    auto par = top.table("particles");
    ph.dp = par.number("dp");
    require(ph.dp > 0, par, "dp", "must be > 0");
    const double h_over_dp = par.number_or("h_over_dp", 2.0);
    require(h_over_dp >= 0.5 && h_over_dp <= 4, par, "h_over_dp", "must be in [0.5, 4]");
    ph.h = h_over_dp * ph.dp;
    c.wall_layers = par.integer_or("wall_layers", 0);
    require(c.wall_layers >= 0, par, "wall_layers", "must be >= 0 (0: enough for full support)");
    if (c.wall_layers == 0) c.wall_layers = static_cast<int>(std::ceil(2 * ph.h / ph.dp - 1e-9));
    par.finish();
    for (int d = 0; d < ph.dim; ++d)
      if (ph.periodic[d]) {
        const double n = (ph.domain_max[d] - ph.domain_min[d]) / ph.dp;
        if (std::abs(n - std::round(n)) > 1e-6 * n)
          dom.fail("max", std::string("the periodic length along ") + "xyz"[d] +
                              " must be a whole number of dp so the lattice closes on itself (it is " +
                              std::to_string(n) + " dp)");
      }

    for (auto& pt : top.tables("phases")) {
      PhaseSetup p;
      p.name = pt.string("name");
      for (const auto& q : ph.phases)
        if (q.name == p.name) pt.fail("name", "phase '" + p.name + "' is defined twice");
      p.rho0 = pt.number("rho0");
      require(p.rho0 > 0, pt, "rho0", "must be > 0");
      p.c0 = pt.number("c0");
      require(p.c0 > 0, pt, "c0", "must be > 0");
      p.gamma = pt.number_or("gamma", 7.0);
      require(p.gamma > 0, pt, "gamma", "must be > 0");
      p.nu = pt.number_or("nu", 0.0);
      require(p.nu >= 0, pt, "nu", "must be >= 0");
      pt.finish();
      ph.phases.push_back(p);
    }
    if (ph.phases.empty()) top.fail_table("at least one [[phases]] entry is required");
    if (ph.phases.size() > static_cast<size_t>(kMaxPhases))
      top.fail("phases", "at most " + std::to_string(kMaxPhases) + " phases");
    read_species(top, c);

    if (top.has("physics")) {
      auto pt = top.table("physics");
      if (pt.has("gravity")) read_vector(pt, "gravity", ph.dim, ph.gravity);
      const std::string pf = pt.string_or("pressure_form", "symmetric");
      require(pf == "symmetric" || pf == "colagrossi", pt, "pressure_form", "must be \"symmetric\" or \"colagrossi\"");
      ph.pressure_form = pf == "colagrossi" ? PressureForm::colagrossi : PressureForm::symmetric;
      const std::string cf = pt.string_or("continuity_form", "standard");
      require(cf == "standard" || cf == "colagrossi", pt, "continuity_form", "must be \"standard\" or \"colagrossi\"");
      ph.continuity_form = cf == "colagrossi" ? ContinuityForm::colagrossi : ContinuityForm::standard;
      ph.use_shared_B = pt.boolean_or("shared_B", false);
      ph.background_pressure = pt.number_or("background_pressure", 0.0);
      ph.laminar = pt.boolean_or("laminar_viscosity", true);
      ph.artificial_alpha = pt.number_or("artificial_viscosity", 0.0);
      require(ph.artificial_alpha >= 0, pt, "artificial_viscosity", "must be >= 0 (0: off)");
      ph.xsph_eps = pt.number_or("xsph", 0.0);
      require(ph.xsph_eps >= 0 && ph.xsph_eps <= 1, pt, "xsph", "must be in [0, 1] (0: off)");
      const std::string dd = pt.string_or("density_diffusion", "none");
      require(dd == "none" || dd == "molteni" || dd == "fourtakas", pt, "density_diffusion",
              "must be \"none\", \"molteni\" or \"fourtakas\"");
      ph.density_diffusion = dd == "molteni"     ? DensityDiffusion::molteni
                             : dd == "fourtakas" ? DensityDiffusion::fourtakas
                                                 : DensityDiffusion::none;
      ph.delta = pt.number_or("delta", 0.1);
      require(ph.delta >= 0, pt, "delta", "must be >= 0");
      read_multiphase_physics(pt, c);
      const std::string da = pt.string_or("diffusion_average", "harmonic");
      require(da == "harmonic" || da == "arithmetic", pt, "diffusion_average",
              "must be \"harmonic\" or \"arithmetic\"");
      ph.transport.average = da == "arithmetic" ? PairAverage::arithmetic : PairAverage::harmonic;
      pt.finish();
    }
    if (ph.laminar && ph.max_nu() == 0 && ph.artificial_alpha == 0)
      top.fail_table("no viscosity: set nu on a phase or physics.artificial_viscosity > 0");

    if (top.has("fluid"))
      for (auto& ft : top.tables("fluid")) {
        FluidRegion r;
        r.where = ft.where();
        r.phase = phase_index(ft, c, "phase");
        r.shape = read_shape(ft, c, false, c.wall_layers);
        if (ft.has("velocity")) read_vector(ft, "velocity", ph.dim, r.velocity);
        r.concentration = read_concentration(ft, c);
        ft.finish();
        c.fluids.push_back(r);
      }
    if (c.fluids.empty()) top.fail_table("at least one [[fluid]] region is required");

    if (top.has("wall"))
      for (auto& wt : top.tables("wall")) {
        WallRegion r;
        r.where = wt.where();
        const std::string name = wt.string_or("name", "wall" + std::to_string(c.walls.size()));
        // Entries naming the same group move together (one prescribed velocity).
        const std::string group = wt.string_or("group", name);
        double velocity[3] = {0, 0, 0};
        const bool has_velocity = wt.has("velocity");
        if (has_velocity) read_vector(wt, "velocity", ph.dim, velocity);
        r.phase = phase_index(wt, c, "phase");
        r.shape = read_shape(wt, c, true, c.wall_layers);
        r.hollow = wt.boolean_or("hollow", false);
        uint32_t fixed = 0;  // species this wall holds at a value (the rest see a zero-flux wall)
        r.concentration = read_concentration(wt, c, &fixed);
        if (r.hollow && r.shape.type != Shape::Type::box && r.shape.type != Shape::Type::sphere)
          wt.fail("hollow", "only a box or a sphere can be hollow");
        int g = -1;
        for (size_t k = 0; k < ph.groups.size(); ++k)
          if (ph.groups[k].name == group) g = static_cast<int>(k);
        if (g < 0) {
          if (ph.groups.size() >= static_cast<size_t>(kMaxGroups))
            wt.fail_table("at most " + std::to_string(kMaxGroups) +
                          " wall groups; give entries that move together the same 'group'");
          WallGroupSetup gs;
          gs.name = group;
          for (int d = 0; d < 3; ++d) gs.velocity[d] = velocity[d];
          ph.groups.push_back(gs);
          g = static_cast<int>(ph.groups.size()) - 1;
          ph.groups[g].fixed_species = fixed;
          ph.groups[g].fixed_value = r.concentration;
        } else {
          if (has_velocity)
            for (int d = 0; d < ph.dim; ++d)
              if (ph.groups[g].velocity[d] != velocity[d])
                wt.fail("velocity", "differs from the velocity of group '" + group + "' given earlier");
          if (fixed != ph.groups[g].fixed_species || r.concentration != ph.groups[g].fixed_value)
            wt.fail_table("entries of wall group '" + group + "' must hold the same concentration");
        }
        wt.finish();
        r.group = g;
        c.walls.push_back(r);
      }
    if (ph.groups.empty()) {
      ph.groups.emplace_back();
      ph.groups.back().name = "none";
    }
    read_multiphase_sections(top, c);

    auto tt = top.table("time");
    c.time.end = tt.number("end");
    require(c.time.end >= 0, tt, "end", "must be >= 0");
    c.time.dt_fixed = tt.number_or("dt", 0.0);
    require(c.time.dt_fixed >= 0, tt, "dt", "must be > 0 (or absent for an adaptive step)");
    c.time.limits.cfl = tt.number_or("cfl", c.time.limits.cfl);
    require(c.time.limits.cfl > 0 && c.time.limits.cfl <= 1, tt, "cfl", "must be in (0, 1]");
    c.time.limits.force = tt.number_or("force_factor", c.time.limits.force);
    require(c.time.limits.force > 0 && c.time.limits.force <= 1, tt, "force_factor", "must be in (0, 1]");
    c.time.limits.viscous = tt.number_or("viscous_factor", c.time.limits.viscous);
    require(c.time.limits.viscous > 0 && c.time.limits.viscous <= 1, tt, "viscous_factor", "must be in (0, 1]");
    c.time.limits.diffusion = tt.number_or("diffusion_factor", c.time.limits.diffusion);
    require(c.time.limits.diffusion > 0 && c.time.limits.diffusion <= 1, tt, "diffusion_factor", "must be in (0, 1]");
    c.time.limits.reaction = tt.number_or("reaction_factor", c.time.limits.reaction);
    require(c.time.limits.reaction > 0 && c.time.limits.reaction <= 1, tt, "reaction_factor", "must be in (0, 1]");
    c.time.output_interval = tt.number_or("output_interval", 0.0);
    require(c.time.output_interval >= 0, tt, "output_interval", "must be >= 0");
    if (tt.has("output_times")) {
      c.time.output_times = tt.numbers("output_times", 0);
      for (double x : c.time.output_times)
        if (x < 0) tt.fail("output_times", "output times must be >= 0");
      // times after the end are never reached (a shortened run with --set time.end=...)
      std::erase_if(c.time.output_times, [&](double x) { return x > c.time.end; });
    }
    const std::string integ = tt.string_or("integrator", "symplectic");
    require(integ == "symplectic" || integ == "verlet", tt, "integrator", "must be \"symplectic\" or \"verlet\"");
    ph.integrator = integ == "verlet" ? Integrator::verlet : Integrator::symplectic;
    ph.verlet_reset = tt.integer_or("verlet_reset", 40);
    require(ph.verlet_reset >= 1, tt, "verlet_reset", "must be >= 1");
    if (tt.has("density_band")) {
      const auto band = tt.numbers("density_band", 2);
      require(band[0] > 0 && band[0] < 1 && band[1] > 1, tt, "density_band",
              "must be [low, high] with 0 < low < 1 < high (rho / rho0)");
      c.time.density_band[0] = band[0];
      c.time.density_band[1] = band[1];
    }
    c.time.history_every = tt.integer_or("history_every", 100);
    require(c.time.history_every > 0, tt, "history_every", "must be > 0");
    tt.finish();

    if (top.has("neighbours")) {
      auto nt = top.table("neighbours");
      ph.skin = nt.number_or("skin", 0.0);
      require(ph.skin >= 0 && ph.skin <= 1, nt, "skin",
              "must be in [0, 1] (a fraction of the support 2h; 0: sort every step)");
      nt.finish();
    }

    if (top.has("output")) {
      auto ot = top.table("output");
      c.output_dir = ot.string_or("directory", "out");
      c.checkpoint_interval = ot.number_or("checkpoint_interval", 0.0);
      require(c.checkpoint_interval >= 0, ot, "checkpoint_interval", "must be >= 0 (0: off)");
      c.checkpoint_wall_interval = ot.number_or("checkpoint_wall_interval", 600.0);
      require(c.checkpoint_wall_interval >= 0, ot, "checkpoint_wall_interval", "must be >= 0 (0: off)");
      read_line_probes(ot, c);
      ot.finish();
    }
    if (c.output_dir.is_relative()) c.output_dir = c.dir / c.output_dir;

    top.finish();
  } catch (const toml::exception& e) {
    throw CaseError(fname + ": " + e.what());
  }
  return c;
}

}  // namespace porosph
