#pragma once
// Places grains of given radii in a box without overlap: random sequential addition first (each grain
// at a uniformly random free position), then, for grains that found no free position, collective
// rearrangement: overlapping grains push each other apart until every constraint holds. RSA alone
// jams near a solid fraction of 0.55 (discs); the rearrangement reaches dense packs (30 % porosity).
#include <string>
#include <vector>

#include "generators/grain_pack.hpp"
#include "generators/rng.hpp"

namespace porosph::meshing::gen {

struct PlacementBox {
  int dim = 2;
  double size[3] = {1, 1, 1};  // [0, size]
  bool periodic[3] = {false, false, false};
  double gap = 0;  // between grains, and between a grain and a non-periodic side
};

struct GrainRequest {
  double r = 0;
  int axis = -1;  // >= 0: the centre's coordinate along axis must lie in [lo, hi]
  double lo = 0, hi = 0;
};

// The margin by which a grain crossing a periodic side overlaps it, and by which one that does not
// stays off it: otherwise the side would cut a sliver far thinner than a particle.
double side_margin(const PlacementBox& b, double r);

// Places the grains in the order given. Returns "" on success, else why it failed.
std::string place_grains(const PlacementBox& b, const std::vector<GrainRequest>& requests, int attempts, Uniform& rng,
                         std::vector<Grain>& out);

}  // namespace porosph::meshing::gen
