#include "io/line_probe.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/history.hpp"
#include "io/io_error.hpp"
#include "physics/kernel.hpp"

namespace porosph {
namespace {

// Fluid particles binned in cells at least one support wide (host side, once per output).
struct Bins {
  int dim = 2;
  int n[3] = {1, 1, 1};
  double lo[3] = {0, 0, 0}, size[3] = {1, 1, 1}, length[3] = {0, 0, 0};
  bool periodic[3] = {false, false, false};
  std::vector<uint32_t> start, items;

  Bins(const ParticleSet& ps, const PhysicsSetup& s) : dim(s.dim) {
    for (int d = 0; d < dim; ++d) {
      lo[d] = s.domain_min[d];
      length[d] = s.domain_max[d] - s.domain_min[d];
      n[d] = std::max(1, static_cast<int>(std::floor(length[d] / s.support())));
      size[d] = length[d] / n[d];
      periodic[d] = s.periodic[d];
    }
    std::vector<uint32_t> cell_of(ps.size(), 0xFFFFFFFFu);
    start.assign(static_cast<size_t>(n[0]) * n[1] * n[2] + 1, 0);
    for (size_t i = 0; i < ps.size(); ++i) {
      if (!Tag::is_fluid(ps.tag[i])) continue;
      int c[3] = {0, 0, 0};
      bool inside = true;
      for (int d = 0; d < dim; ++d) {
        c[d] = static_cast<int>(std::floor((ps.pos[d][i] - lo[d]) / size[d]));
        inside = inside && c[d] >= 0 && c[d] < n[d];
      }
      if (!inside) continue;
      cell_of[i] = key(c);
      ++start[cell_of[i] + 1];
    }
    for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    items.resize(start.back());
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < ps.size(); ++i)
      if (cell_of[i] != 0xFFFFFFFFu) items[fill[cell_of[i]]++] = static_cast<uint32_t>(i);
  }
  uint32_t key(const int c[3]) const { return static_cast<uint32_t>(c[0] + n[0] * (c[1] + n[1] * c[2])); }

  // visit(i) for every binned particle of the cells around x (periodic cells wrapped).
  template <class Visit>
  void around(const double x[3], Visit&& visit) const {
    int c0[3] = {0, 0, 0}, lo_c[3] = {0, 0, 0}, hi_c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      c0[d] = static_cast<int>(std::floor((x[d] - lo[d]) / size[d]));
      lo_c[d] = c0[d] - 1;
      hi_c[d] = c0[d] + 1;
    }
    int c[3] = {0, 0, 0};
    for (c[2] = lo_c[2]; c[2] <= hi_c[2]; ++c[2])
      for (c[1] = lo_c[1]; c[1] <= hi_c[1]; ++c[1])
        for (c[0] = lo_c[0]; c[0] <= hi_c[0]; ++c[0]) {
          int w[3] = {c[0], c[1], c[2]};
          bool valid = true;
          for (int d = 0; d < dim; ++d) {
            if (periodic[d]) w[d] = ((w[d] % n[d]) + n[d]) % n[d];
            valid = valid && w[d] >= 0 && w[d] < n[d];
          }
          if (!valid) continue;
          const uint32_t k = key(w);
          for (uint32_t a = start[k]; a < start[k + 1]; ++a) visit(items[a]);
        }
  }
};

}  // namespace

LineProbeWriter::LineProbeWriter(const std::filesystem::path& path, const LineProbe& probe, const PhysicsSetup& setup,
                                 size_t resume_outputs)
    : path_(path), probe_(probe), setup_(setup) {
  std::string head = "time,s,x,y";
  if (setup.dim == 3) head += ",z";
  head += ",support,density";
  for (const auto& sp : setup.transport.species) head += ",C." + sp.name;
  head += "\n";
  if (resume_outputs == kFresh) {
    f_ = open_csv(path, head);
    return;
  }
  // Each output wrote `points` rows; rows of outputs after the checkpoint would be written again.
  const size_t rows = resume_outputs * static_cast<size_t>(probe.points);
  size_t kept = 0;
  f_ = open_csv(path, head, [&](const std::string&) { return kept++ < rows; });
}

LineProbeWriter::~LineProbeWriter() {
  if (f_) std::fclose(f_);
}

// Shepard-normalised SPH interpolation (PHYSICS.md §1): A(x) = sum_j V_j A_j W_j / sum_j V_j W_j, V = m/rho;
// support = sum_j V_j W_j is about 1 inside the fluid and drops towards 0 outside it.
void LineProbeWriter::write(const ParticleSet& ps, double t) {
  const int dim = setup_.dim;
  const Bins bins(ps, setup_);
  const double support2 = setup_.support() * setup_.support();
  const auto w2 = Wendland<2, double>::make(setup_.h);
  const auto w3 = Wendland<3, double>::make(setup_.h);
  const size_t ns = std::min(setup_.transport.species.size(), ps.conc.size());
  double len = 0;
  for (int d = 0; d < dim; ++d) len += (probe_.to[d] - probe_.from[d]) * (probe_.to[d] - probe_.from[d]);
  len = std::sqrt(len);
  std::string block;
  char buf[64];
  std::vector<double> sum(ns);
  for (int k = 0; k < probe_.points; ++k) {
    const double a = static_cast<double>(k) / (probe_.points - 1);
    double x[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) x[d] = probe_.from[d] + a * (probe_.to[d] - probe_.from[d]);
    double wsum = 0, rho = 0;
    std::fill(sum.begin(), sum.end(), 0.0);
    auto visit = [&](uint32_t j) {
      double r2 = 0;
      for (int d = 0; d < dim; ++d) {
        double r = x[d] - ps.pos[d][j];
        if (bins.periodic[d]) r -= bins.length[d] * std::round(r / bins.length[d]);
        r2 += r * r;
      }
      if (r2 >= support2) return;
      const double w = (dim == 2 ? w2.w(r2) : w3.w(r2)) * ps.mass[j] / ps.rho[j];
      wsum += w;
      rho += w * ps.rho[j];
      for (size_t s = 0; s < ns; ++s) sum[s] += w * ps.conc[s][j];
    };
    bins.around(x, visit);
    const double inv = wsum > 0 ? 1.0 / wsum : std::nan("");
    std::snprintf(buf, sizeof buf, "%.10g,%.10g", t, a * len);
    block += buf;
    for (int d = 0; d < dim; ++d) {
      std::snprintf(buf, sizeof buf, ",%.10g", x[d]);
      block += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.10g,%.10g", wsum, rho * inv);
    block += buf;
    for (size_t s = 0; s < ns; ++s) {
      std::snprintf(buf, sizeof buf, ",%.10g", sum[s] * inv);
      block += buf;
    }
    block += "\n";
  }
  if (std::fwrite(block.data(), 1, block.size(), f_) != block.size() || std::fflush(f_) != 0)
    throw IoError("cannot write '" + path_.string() + "': " + std::strerror(errno));
}

}  // namespace porosph
