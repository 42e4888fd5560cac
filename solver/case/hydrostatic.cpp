#include "case/hydrostatic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "physics/eos.hpp"

namespace porosph {

void apply_hydrostatic_start(ParticleSet& ps, const PhysicsSetup& s) {
  int axis = -1;
  for (int d = 0; d < s.dim; ++d)
    if (s.gravity[d] != 0) axis = d;
  if (axis < 0) return;
  const double g = std::abs(s.gravity[axis]);
  const double up = s.gravity[axis] < 0 ? 1.0 : -1.0;  // against gravity
  const double B = s.use_shared_B ? s.shared_B() : 0.0;
  std::vector<TaitEos<double>> eos;
  for (const auto& ph : s.phases)
    eos.push_back(TaitEos<double>::make(ph.rho0, ph.c0, ph.gamma, B, s.background_pressure));

  struct Item {
    int64_t column;
    double height;
    uint32_t index;
  };
  std::vector<Item> items;
  for (size_t i = 0; i < ps.size(); ++i) {
    if (!Tag::is_fluid(ps.tag[i])) continue;
    int64_t col = 0;
    for (int d = s.dim - 1; d >= 0; --d) {
      if (d == axis) continue;
      const auto k = static_cast<int64_t>(std::floor((ps.pos[d][i] - s.domain_min[d]) / s.dp));
      col = col * 4000003 + k;  // bins along the other axes (a few million per axis at most)
    }
    items.push_back({col, up * ps.pos[axis][i], static_cast<uint32_t>(i)});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.column != b.column ? a.column < b.column : a.height > b.height;
  });
  double p = 0;
  for (size_t k = 0; k < items.size(); ++k) {
    if (k == 0 || items[k].column != items[k - 1].column) p = 0;
    const uint32_t i = items[k].index;
    const int phase = static_cast<int>(Tag::phase(ps.tag[i]));
    const double half = 0.5 * s.phases[phase].rho0 * g * s.dp;
    p += half;
    ps.rho[i] = eos[phase].density(p + s.background_pressure);
    p += half;
  }
}

}  // namespace porosph
