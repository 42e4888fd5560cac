#include "shepard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics/kernel.hpp"

namespace porosph::foam {

namespace {

// Uniform cells of at least the kernel support, particles sorted by cell: a point's neighbours lie in
// its own cell and the adjacent ones.
class CellGrid {
 public:
  CellGrid(const std::vector<Vec3>& pts, const ShepardSettings& s) : s_(s) {
    const double support = 2 * s.h;
    for (int d = 0; d < 3; ++d) {
      n_[d] = 1;
      lo_[d] = 0;
      size_[d] = 1;
      period_[d] = 0;
      if (d >= s.dim) continue;
      if (s.periodic[d]) {
        period_[d] = s.box_max[d] - s.box_min[d];
        lo_[d] = s.box_min[d];
        n_[d] = std::max<long>(1, static_cast<long>(std::floor(period_[d] / support)));
        size_[d] = period_[d] / static_cast<double>(n_[d]);
      } else {
        double lo = std::numeric_limits<double>::max(), hi = -lo;
        for (const auto& p : pts) {
          lo = std::min(lo, p[d]);
          hi = std::max(hi, p[d]);
        }
        lo_[d] = lo;
        size_[d] = support;
        n_[d] = std::max<long>(1, static_cast<long>(std::ceil((hi - lo) / support)));
        // A sparse cloud over a huge box would make a huge grid; coarser cells stay correct.
        constexpr long kMaxCellsPerAxis = 4096;
        if (n_[d] > kMaxCellsPerAxis) {
          n_[d] = kMaxCellsPerAxis;
          size_[d] = (hi - lo) / static_cast<double>(n_[d]) * (1 + 1e-12);
        }
      }
    }
    const size_t ncells = static_cast<size_t>(n_[0] * n_[1] * n_[2]);
    start_.assign(ncells + 1, 0);
    std::vector<size_t> key(pts.size());
    for (size_t j = 0; j < pts.size(); ++j) {
      long c[3];
      for (int d = 0; d < 3; ++d) c[d] = std::clamp(axis_index(pts[j][d], d), 0L, n_[d] - 1);
      key[j] = linear(c);
      ++start_[key[j] + 1];
    }
    for (size_t k = 0; k < ncells; ++k) start_[k + 1] += start_[k];
    order_.resize(pts.size());
    std::vector<size_t> fill(start_.begin(), start_.end() - 1);
    for (size_t j = 0; j < pts.size(); ++j) order_[fill[key[j]]++] = j;
  }

  // Cell index along axis d (periodic axes wrap; others may fall outside [0, n)).
  long axis_index(double x, int d) const {
    if (d >= s_.dim) return 0;
    long i = static_cast<long>(std::floor((x - lo_[d]) / size_[d]));
    if (period_[d] > 0) i = ((i % n_[d]) + n_[d]) % n_[d];
    return i;
  }

  // Squared distance with minimum images on periodic axes, in the SPH's dimension.
  double distance2(const Vec3& a, const Vec3& b) const {
    double r2 = 0;
    for (int d = 0; d < s_.dim; ++d) {
      double dx = a[d] - b[d];
      if (period_[d] > 0) dx -= period_[d] * std::round(dx / period_[d]);
      r2 += dx * dx;
    }
    return r2;
  }

  // Calls f(j) for every particle j in the cells whose offsets from the point's cell lie in
  // [-r, r] per axis and (when shell) at Chebyshev distance exactly r; each cell at most once.
  template <class F>
  void for_cells_around(const Vec3& x, long r, bool shell, F&& f) const {
    long c0[3];
    for (int d = 0; d < 3; ++d) c0[d] = std::clamp(axis_index(x[d], d), 0L, n_[d] - 1);
    long lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = hi[d] = 0;
      if (n_[d] == 1) continue;
      lo[d] = -r;
      hi[d] = r;
      if (period_[d] > 0 && 2 * r + 1 > n_[d]) {  // the ring wraps onto itself: visit each cell once
        lo[d] = -(n_[d] / 2);
        hi[d] = lo[d] + n_[d] - 1;
      }
    }
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long k = lo[1]; k <= hi[1]; ++k)
        for (long m = lo[2]; m <= hi[2]; ++m) {
          if (shell && std::max({std::labs(i), std::labs(k), std::labs(m)}) != r) continue;
          long c[3] = {c0[0] + i, c0[1] + k, c0[2] + m};
          bool inside = true;
          for (int d = 0; d < 3; ++d) {
            if (period_[d] > 0)
              c[d] = ((c[d] % n_[d]) + n_[d]) % n_[d];
            else if (c[d] < 0 || c[d] >= n_[d])
              inside = false;
          }
          if (!inside) continue;
          const size_t key = linear(c);
          for (size_t q = start_[key]; q < start_[key + 1]; ++q) f(order_[q]);
        }
  }

  long max_ring() const { return std::max({n_[0], n_[1], n_[2]}); }
  double min_cell_size() const {
    double s = std::numeric_limits<double>::max();
    for (int d = 0; d < s_.dim; ++d) s = std::min(s, size_[d]);
    return s;
  }

 private:
  size_t linear(const long c[3]) const { return static_cast<size_t>((c[2] * n_[1] + c[1]) * n_[0] + c[0]); }
  ShepardSettings s_;
  long n_[3];
  double lo_[3], size_[3], period_[3];
  std::vector<size_t> start_, order_;
};

}  // namespace

ShepardInterpolator::ShepardInterpolator(const std::vector<Vec3>& particles, const std::vector<double>& volumes,
                                         const std::vector<Vec3>& targets, const ShepardSettings& s) {
  if (s.dim != 2 && s.dim != 3) throw std::invalid_argument("dimension must be 2 or 3");
  if (!(s.h > 0)) throw std::invalid_argument("smoothing length h must be > 0");
  if (particles.empty()) throw std::invalid_argument("no particles to interpolate from");
  if (volumes.size() != particles.size()) throw std::invalid_argument("one volume per particle is needed");
  const CellGrid grid(particles, s);
  const double support2 = 4 * s.h * s.h;
  const auto w2 = Wendland<2, double>::make(s.h);
  const auto w3 = Wendland<3, double>::make(s.h);
  auto w = [&](double r2) { return s.dim == 2 ? w2.w(r2) : w3.w(r2); };

  offsets_.reserve(targets.size() + 1);
  offsets_.push_back(0);
  support_.resize(targets.size());
  for (size_t t = 0; t < targets.size(); ++t) {
    const Vec3& x = targets[t];
    const size_t row = index_.size();
    double sum_w = 0, sum_vw = 0;
    grid.for_cells_around(x, 1, false, [&](size_t j) {
      const double r2 = grid.distance2(x, particles[j]);
      if (r2 >= support2) return;
      const double wj = w(r2);
      if (wj <= 0) return;
      index_.push_back(j);
      weight_.push_back(wj);
      sum_w += wj;
      sum_vw += volumes[j] * wj;
    });
    support_[t] = sum_vw;
    if (sum_w > 0 && sum_vw >= s.min_support) {
      for (size_t q = row; q < index_.size(); ++q) weight_[q] /= sum_w;
    } else {
      ++fallback_count_;
      index_.resize(row);
      weight_.resize(row);
      if (s.fallback == ShepardSettings::Fallback::nearest) {
        size_t best = 0;
        double best2 = std::numeric_limits<double>::max();
        const double cell = grid.min_cell_size();
        for (long r = 0; r <= grid.max_ring(); ++r) {
          grid.for_cells_around(x, r, true, [&](size_t j) {
            const double r2 = grid.distance2(x, particles[j]);
            if (r2 < best2 || (r2 == best2 && j < best)) {
              best2 = r2;
              best = j;
            }
          });
          // every cell not yet visited is at least r cells away
          if (best2 < std::numeric_limits<double>::max() && std::sqrt(best2) <= r * cell) break;
        }
        index_.push_back(best);
        weight_.push_back(1.0);
      }
    }
    offsets_.push_back(index_.size());
  }
}

std::vector<double> ShepardInterpolator::apply(const std::vector<double>& values, int components) const {
  std::vector<double> out(targets() * static_cast<size_t>(components), 0.0);
  for (size_t t = 0; t < targets(); ++t)
    for (size_t q = offsets_[t]; q < offsets_[t + 1]; ++q)
      for (int c = 0; c < components; ++c) out[t * components + c] += weight_[q] * values[index_[q] * components + c];
  return out;
}

}  // namespace porosph::foam
