#pragma once
// A particle's kind, phase and group packed in one 32-bit word, so that the neighbour loop reads one
// value per neighbour to learn how to treat it.
#include "core/hd.hpp"

namespace porosph {

enum class Kind : uint32_t { fluid = 0, wall = 1 };

constexpr int kMaxPhases = 8;      // fluid phases (and the phase a wall borrows its EOS from)
constexpr int kMaxGroups = 16;     // wall groups: each has its own prescribed motion
constexpr int kMaxSpecies = 8;     // transported species (concentrations), each its own array
constexpr int kMaxReactions = 16;  // reactions, decays included (one per decaying species)

struct Tag {
  // bits 0-3 kind, 4-11 phase, 12-19 group
  PSPH_HD static uint32_t make(Kind k, uint32_t phase, uint32_t group) {
    return static_cast<uint32_t>(k) | (phase << 4) | (group << 12);
  }
  PSPH_HD static Kind kind(uint32_t t) { return static_cast<Kind>(t & 0xFu); }
  PSPH_HD static bool is_fluid(uint32_t t) { return (t & 0xFu) == 0u; }
  PSPH_HD static bool is_wall(uint32_t t) { return (t & 0xFu) == 1u; }
  PSPH_HD static uint32_t phase(uint32_t t) { return (t >> 4) & 0xFFu; }
  PSPH_HD static uint32_t group(uint32_t t) { return (t >> 12) & 0xFFu; }
};

}  // namespace porosph
