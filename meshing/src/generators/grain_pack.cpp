#include "generators/grain_pack.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "generators/grain_placement.hpp"
#include "generators/rng.hpp"

namespace porosph::meshing::gen {

namespace {

double ball_measure(double r, int dim) { return dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r; }

// Part of a grain (centre c, radius r) on the side x < c + u r of a plane, u in [-1, 1].
double cap_below(double u, double r, int dim) {
  u = std::clamp(u, -1.0, 1.0);
  if (dim == 2) return r * r * (u * std::sqrt(1 - u * u) + std::asin(u) + M_PI / 2);
  return M_PI * r * r * r * (u - u * u * u / 3 + 2.0 / 3.0);
}

// Length of [c - w, c + w] inside [lo, hi].
double clipped_length(double c, double w, double lo, double hi) {
  return std::max(0.0, std::min(c + w, hi) - std::max(c - w, lo));
}

// Area of the disc (centre cy, cz; radius r) inside the rectangle [lo1, hi1] x [lo2, hi2], by the
// midpoint rule in the angle (x = c + r sin t keeps the integrand smooth).
double clipped_disc(double c1, double c2, double r, double lo1, double hi1, double lo2, double hi2) {
  if (r <= 0) return 0;
  const double t0 = std::asin(std::clamp((lo1 - c1) / r, -1.0, 1.0));
  const double t1 = std::asin(std::clamp((hi1 - c1) / r, -1.0, 1.0));
  if (t1 <= t0) return 0;
  const int n = 2000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * (k + 0.5) / n;
    sum += clipped_length(c2, r * std::cos(t), lo2, hi2) * r * std::cos(t);
  }
  return sum * (t1 - t0) / n;
}

double clipped_ball(const Grain& g, const double lo[3], const double hi[3], int dim) {
  if (dim == 2) return clipped_disc(g.c[0], g.c[1], g.r, lo[0], hi[0], lo[1], hi[1]);
  const double t0 = std::asin(std::clamp((lo[0] - g.c[0]) / g.r, -1.0, 1.0));
  const double t1 = std::asin(std::clamp((hi[0] - g.c[0]) / g.r, -1.0, 1.0));
  if (t1 <= t0) return 0;
  const int n = 400;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * (k + 0.5) / n;
    const double rho = g.r * std::cos(t);
    sum += clipped_disc(g.c[1], g.c[2], rho, lo[1], hi[1], lo[2], hi[2]) * g.r * std::cos(t);
  }
  return sum * (t1 - t0) / n;
}

}  // namespace

double Pack::box_measure() const {
  double v = 1;
  for (int d = 0; d < dim; ++d) v *= max[d] - min[d];
  return v;
}

double Pack::solid_measure() const {
  double sum = 0;
  for (const Grain& g : grains) {
    bool crosses = false;
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      const bool clip = d < dim && !periodic[d];
      lo[d] = clip ? min[d] : -1e300;
      hi[d] = clip ? max[d] : 1e300;
      crosses = crosses || (clip && (g.c[d] - g.r < min[d] || g.c[d] + g.r > max[d]));
    }
    sum += crosses ? clipped_ball(g, lo, hi, dim) : ball_measure(g.r, dim);
  }
  return sum;
}

double Pack::slab_porosity(int axis, double lo, double hi) const {
  double solid = 0;
  const double period = max[axis] - min[axis];
  for (const Grain& g : grains)
    for (int image = -1; image <= 1; ++image) {
      if (image != 0 && !periodic[axis]) continue;
      const double c = g.c[axis] + image * period;
      solid += cap_below((hi - c) / g.r, g.r, dim) - cap_below((lo - c) / g.r, g.r, dim);
    }
  double slab = hi - lo;
  for (int d = 0; d < dim; ++d)
    if (d != axis) slab *= max[d] - min[d];
  return 1 - solid / slab;
}

namespace {

// Radii from U[r_min, r_max] until their measure reaches `target`, then scaled by one factor so that it
// is met exactly. Returns the factor.
double draw_radii(double target, const RandomPackOptions& o, Uniform& rng, std::vector<double>& radii) {
  double sum = 0;
  const size_t first = radii.size();
  while (sum < target) {
    const double r = rng(o.r_min, o.r_max);
    radii.push_back(r);
    sum += ball_measure(r, o.dim);
  }
  const double scale = sum > 0 ? std::pow(target / sum, 1.0 / o.dim) : 1;
  for (size_t i = first; i < radii.size(); ++i) radii[i] *= scale;
  return scale;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void start_pack(const RandomPackOptions& o, Pack& p) {
  if (o.dim != 2 && o.dim != 3) throw GeneratorError("the dimension must be 2 or 3");
  p.dim = o.dim;
  for (int d = 0; d < 3; ++d) {
    p.min[d] = 0;
    p.max[d] = d < o.dim ? o.size[d] : 0;
    p.periodic[d] = d < o.dim && o.periodic[d];
  }
}

std::string box_text(const RandomPackOptions& o, const Pack& p) {
  std::string s = "box [0, " + fmt(o.size[0]) + "] x [0, " + fmt(o.size[1]) + "]";
  if (o.dim == 3) s += " x [0, " + fmt(o.size[2]) + "]";
  std::string per;
  for (int d = 0; d < o.dim; ++d)
    if (p.periodic[d]) per += std::string(per.empty() ? "" : ", ") + "xyz"[d];
  return s + ", periodic along " + (per.empty() ? "no axis" : per);
}

PlacementBox placement_box(const RandomPackOptions& o) {
  if (!(o.r_min > 0) || o.r_max < o.r_min) throw GeneratorError("radii must satisfy 0 < r_min <= r_max");
  if (o.min_gap < 0) throw GeneratorError("the minimum gap must be >= 0");
  if (o.attempts < 1) throw GeneratorError("attempts must be >= 1");
  PlacementBox b;
  b.dim = o.dim;
  for (int d = 0; d < 3; ++d) {
    b.size[d] = d < o.dim ? o.size[d] : 1;
    b.periodic[d] = d < o.dim && o.periodic[d];
    if (d < o.dim && !(o.size[d] > 0)) throw GeneratorError("the box size must be > 0 along every axis");
  }
  b.gap = o.min_gap;
  return b;
}

void place(const RandomPackOptions& o, const std::vector<GrainRequest>& requests, Pack& p) {
  Uniform rng(o.seed);
  const std::string why = place_grains(placement_box(o), requests, o.attempts, rng, p.grains);
  if (why.empty()) return;
  std::ostringstream s;
  s << "cannot place " << requests.size() << " grains with radii in [" << fmt(o.r_min) << ", " << fmt(o.r_max)
    << "] and a minimum gap of " << fmt(o.min_gap) << ": " << why
    << "; raise the porosity, lower the gap, or widen the radius range (small grains fill gaps)";
  throw GeneratorError(s.str());
}

}  // namespace

Pack random_pack(const RandomPackOptions& o) {
  Pack p;
  start_pack(o, p);
  if (!(o.porosity > 0 && o.porosity < 1)) throw GeneratorError("the porosity must lie in (0, 1)");
  placement_box(o);                             // checks the options before radii are drawn
  Uniform rng(o.seed ^ 0x9e3779b97f4a7c15ULL);  // radii apart from positions
  std::vector<double> radii;
  const double scale = draw_radii((1 - o.porosity) * p.box_measure(), o, rng, radii);
  std::sort(radii.begin(), radii.end(), std::greater<>());
  std::vector<GrainRequest> requests;
  for (double r : radii) requests.push_back({r, -1, 0, 0});
  place(o, requests, p);
  p.description = {"random pack of " + std::to_string(p.grains.size()) + (o.dim == 2 ? " discs" : " spheres") + ", " +
                       box_text(o, p),
                   "target porosity " + fmt(o.porosity) + " (exact for the radii below: " + fmt(p.porosity()) + ")",
                   "radii uniform in [" + fmt(o.r_min) + ", " + fmt(o.r_max) + "], all scaled by " + fmt(scale) +
                       " to meet the porosity; minimum gap " + fmt(o.min_gap) + "; seed " + std::to_string(o.seed)};
  return p;
}

Pack graded_pack(const GradedPackOptions& g) {
  const RandomPackOptions& o = g.base;
  Pack p;
  start_pack(o, p);
  if (g.axis < 0 || g.axis >= o.dim) throw GeneratorError("the graded axis must be one of the box's axes");
  if (o.periodic[g.axis]) throw GeneratorError("the graded axis cannot be periodic (its two ends differ)");
  for (double phi : {g.porosity_from, g.porosity_to})
    if (!(phi > 0 && phi < 1)) throw GeneratorError("porosities must lie in (0, 1)");
  if (g.bins < 1) throw GeneratorError("bins must be >= 1");
  placement_box(o);
  const double len = o.size[g.axis], slab = len / g.bins;
  Uniform rng(o.seed ^ 0x9e3779b97f4a7c15ULL);
  struct Item {
    double r;
    int bin;
  };
  std::vector<Item> items;
  for (int b = 0; b < g.bins; ++b) {
    const double t = (b + 0.5) / g.bins;
    const double phi = g.porosity_from + t * (g.porosity_to - g.porosity_from);
    std::vector<double> radii;
    draw_radii((1 - phi) * p.box_measure() / g.bins, o, rng, radii);
    for (double r : radii) items.push_back({r, b});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.r > b.r; });
  std::vector<GrainRequest> requests;
  for (const Item& it : items) requests.push_back({it.r, g.axis, it.bin * slab, (it.bin + 1) * slab});
  place(o, requests, p);
  const char axis = "xyz"[g.axis];
  p.description = {"porosity-graded pack of " + std::to_string(p.grains.size()) + (o.dim == 2 ? " discs" : " spheres") +
                       ", " + box_text(o, p),
                   "porosity " + fmt(g.porosity_from) + " at " + axis + " = 0 to " + fmt(g.porosity_to) + " at " +
                       axis + " = " + fmt(len) + ", " + std::to_string(g.bins) + " slabs; mean " + fmt(p.porosity()),
                   "radii uniform in [" + fmt(o.r_min) + ", " + fmt(o.r_max) +
                       "] (scaled per slab to meet its porosity); minimum gap " + fmt(o.min_gap) + "; seed " +
                       std::to_string(o.seed)};
  std::string profile = "slab porosity:";
  for (int b = 0; b < g.bins; ++b)
    profile.append(" ").append(fmt(std::round(p.slab_porosity(g.axis, b * slab, (b + 1) * slab) * 1000) / 1000));
  p.description.push_back(profile);
  return p;
}

}  // namespace porosph::meshing::gen
