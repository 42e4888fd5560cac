#include "generators/grain_placement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace porosph::meshing::gen {

double side_margin(const PlacementBox& b, double r) { return std::max(0.5 * b.gap, 0.05 * r); }

namespace {

// Grains binned in cells at least one grain interaction wide, rebuilt when grains move.
class Grid {
 public:
  Grid(const PlacementBox& b, double reach) : b_(b) {
    for (int d = 0; d < 3; ++d) {
      n_[d] = d < b.dim ? std::max(1, static_cast<int>(std::floor(b.size[d] / reach))) : 1;
      brute_ = brute_ || (d < b.dim && n_[d] < 3);  // a periodic neighbour would be visited twice
    }
    cells_.resize(static_cast<size_t>(n_[0]) * n_[1] * n_[2]);
  }
  void clear() {
    for (auto& c : cells_) c.clear();
  }
  void add(const Grain& g, int id) { cells_[index_of(g)].push_back(id); }
  // Calls f(id) for every grain that may interact with g.
  template <class F>
  void near(const Grain& g, size_t count, F&& f) const {
    if (brute_) {
      for (size_t i = 0; i < count; ++i) f(static_cast<int>(i));
      return;
    }
    int c[3];
    cell_of(g, c);
    int o[3];
    const int oz = b_.dim == 3 ? 1 : 0;
    for (o[2] = -oz; o[2] <= oz; ++o[2])
      for (o[1] = -1; o[1] <= 1; ++o[1])
        for (o[0] = -1; o[0] <= 1; ++o[0]) {
          int k[3];
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            k[d] = c[d] + o[d];
            if (d >= b_.dim) continue;
            if (b_.periodic[d])
              k[d] = (k[d] + n_[d]) % n_[d];
            else if (k[d] < 0 || k[d] >= n_[d])
              skip = true;
          }
          if (skip) continue;
          for (int i : cells_[k[0] + n_[0] * (k[1] + n_[1] * k[2])]) f(i);
        }
  }

 private:
  const PlacementBox& b_;
  int n_[3] = {1, 1, 1};
  bool brute_ = false;
  std::vector<std::vector<int>> cells_;

  void cell_of(const Grain& g, int c[3]) const {
    for (int d = 0; d < 3; ++d)
      c[d] = d < b_.dim ? std::clamp(static_cast<int>(std::floor(g.c[d] / b_.size[d] * n_[d])), 0, n_[d] - 1) : 0;
  }
  size_t index_of(const Grain& g) const {
    int c[3];
    cell_of(g, c);
    return static_cast<size_t>(c[0] + n_[0] * (c[1] + n_[1] * c[2]));
  }
};

class Placement {
 public:
  Placement(const PlacementBox& b, const std::vector<GrainRequest>& req, Uniform& rng, std::vector<Grain>& g)
      : b_(b), req_(req), rng_(rng), g_(g), grid_(b, 2 * max_radius(req) + b.gap) {}

  std::string run(int attempts) {
    bool dense = false;
    for (size_t i = 0; i < req_.size(); ++i) {
      double from[3], to[3];
      if (!centre_range(req_[i], from, to)) {
        std::ostringstream s;
        s << "a grain of radius " << req_[i].r << " does not fit in the box with a gap of " << b_.gap;
        return s.str();
      }
      // Random sequential addition; without a free spot, the least overlapping one tried.
      Grain best;
      double best_overlap = 1e300;
      for (int a = 0; a < attempts && best_overlap > 0; ++a) {
        Grain g;
        g.r = req_[i].r;
        for (int d = 0; d < b_.dim; ++d) g.c[d] = rng_(from[d], to[d]);
        const double ov = overlap(g, g_.size()) + side_violation(g);
        if (ov < best_overlap) {
          best_overlap = ov;
          best = g;
        }
      }
      dense = dense || best_overlap > 0;
      grid_.add(best, static_cast<int>(g_.size()));
      g_.push_back(best);
    }
    if (dense && !relax()) {
      std::ostringstream s;
      s << "the grains still overlap after " << kSweeps << " rearrangement sweeps (largest overlap " << worst_ << ")";
      return s.str();
    }
    return "";
  }

 private:
  static constexpr int kSweeps = 20000;
  static constexpr double kTolerance = 1e-10;  // relative: overlaps and moves below it count as none
  const PlacementBox& b_;
  const std::vector<GrainRequest>& req_;
  Uniform& rng_;
  std::vector<Grain>& g_;
  Grid grid_;
  double worst_ = 0;

  static double max_radius(const std::vector<GrainRequest>& req) {
    double r = 0;
    for (const auto& q : req) r = std::max(r, q.r);
    return r;
  }

  // The box the centre must lie in (periodic axes: the whole period).
  bool centre_range(const GrainRequest& q, double from[3], double to[3]) const {
    for (int d = 0; d < 3; ++d) {
      from[d] = to[d] = 0;
      if (d >= b_.dim) continue;
      from[d] = b_.periodic[d] ? 0 : q.r + b_.gap;
      to[d] = b_.periodic[d] ? b_.size[d] : b_.size[d] - q.r - b_.gap;
      if (d == q.axis) {
        from[d] = std::max(from[d], q.lo);
        to[d] = std::min(to[d], q.hi);
      }
      if (to[d] < from[d]) return false;
    }
    return true;
  }

  // Vector from b to a, the nearest periodic image.
  void separation(const Grain& a, const Grain& b, double u[3]) const {
    for (int d = 0; d < 3; ++d) {
      u[d] = d < b_.dim ? a.c[d] - b.c[d] : 0;
      if (d < b_.dim && b_.periodic[d]) u[d] -= b_.size[d] * std::round(u[d] / b_.size[d]);
    }
  }

  // Largest shortfall of g's distance to the first `count` grains (0: clear of all of them).
  double overlap(const Grain& g, size_t count) const {
    double worst = 0;
    grid_.near(g, count, [&](int i) {
      if (static_cast<size_t>(i) >= count) return;
      double u[3];
      separation(g, g_[i], u);
      const double need = g.r + g_[i].r + b_.gap;
      const double d2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
      if (d2 < need * need) worst = std::max(worst, need - std::sqrt(d2));
    });
    return worst;
  }

  double side_violation(const Grain& g) const {
    double worst = 0;
    const double m = side_margin(b_, g.r);
    for (int d = 0; d < b_.dim; ++d) {
      if (!b_.periodic[d]) continue;
      const double s = std::min(g.c[d], b_.size[d] - g.c[d]);
      worst = std::max(worst, m - std::abs(s - g.r));
    }
    return worst;
  }

  // Moves grain i back into its allowed box; returns how far it had strayed.
  double constrain(size_t i) {
    Grain& g = g_[i];
    double from[3], to[3], moved = 0;
    centre_range(req_[i], from, to);
    const double m = side_margin(b_, g.r);
    for (int d = 0; d < b_.dim; ++d) {
      if (b_.periodic[d]) {
        g.c[d] -= b_.size[d] * std::floor(g.c[d] / b_.size[d]);
        // Off the tangent position: cross the side clearly or keep clear of it, whichever is nearer.
        const bool low = g.c[d] < b_.size[d] - g.c[d];
        const double s = low ? g.c[d] : b_.size[d] - g.c[d];
        if (std::abs(s - g.r) < m) {
          const double target = s > g.r ? g.r + m : g.r - m;
          moved = std::max(moved, std::abs(target - s));
          g.c[d] = low ? target : b_.size[d] - target;
          g.c[d] -= b_.size[d] * std::floor(g.c[d] / b_.size[d]);
        }
      }
      if (d == req_[i].axis || !b_.periodic[d]) {
        const double c = std::clamp(g.c[d], from[d], to[d]);
        moved = std::max(moved, std::abs(c - g.c[d]));
        g.c[d] = c;
      }
    }
    return moved;
  }

  // Collective rearrangement: every overlapping pair is pushed apart a little beyond contact, the
  // larger grain moving less; then each grain is put back into its box. Until nothing overlaps.
  bool relax() {
    for (int sweep = 0; sweep < kSweeps; ++sweep) {
      worst_ = 0;
      grid_.clear();
      for (size_t i = 0; i < g_.size(); ++i) grid_.add(g_[i], static_cast<int>(i));
      for (size_t i = 0; i < g_.size(); ++i) {
        grid_.near(g_[i], g_.size(), [&](int j) {
          if (static_cast<size_t>(j) <= i) return;
          Grain &a = g_[i], &b = g_[j];
          double u[3];
          separation(a, b, u);
          const double need = a.r + b.r + b_.gap;
          double dist = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
          if (dist >= need * (1 - kTolerance)) return;  // round-off would otherwise never settle
          worst_ = std::max(worst_, need - dist);
          if (dist == 0) {  // coincident centres: any direction
            u[0] = rng_(-1, 1);
            u[1] = rng_(-1, 1);
            u[2] = b_.dim == 3 ? rng_(-1, 1) : 0;
            dist = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
          }
          const double push = 1.05 * (need - dist) + 1e-9 * need;
          const double ma = std::pow(a.r, b_.dim), mb = std::pow(b.r, b_.dim);
          for (int d = 0; d < b_.dim; ++d) {
            a.c[d] += push * mb / (ma + mb) * u[d] / dist;
            b.c[d] -= push * ma / (ma + mb) * u[d] / dist;
          }
        });
      }
      for (size_t i = 0; i < g_.size(); ++i) {
        const double moved = constrain(i);
        if (moved > kTolerance * g_[i].r) worst_ = std::max(worst_, moved);
      }
      if (worst_ == 0) return true;
    }
    return false;
  }
};

}  // namespace

std::string place_grains(const PlacementBox& b, const std::vector<GrainRequest>& requests, int attempts, Uniform& rng,
                         std::vector<Grain>& out) {
  out.clear();
  return Placement(b, requests, rng, out).run(attempts);
}

}  // namespace porosph::meshing::gen
