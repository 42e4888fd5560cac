#pragma once
// The multiphase keys of case.toml (docs/case-file.md): [physics] viscosity_mean, pressure_gradient,
// hydrostatic_start; the [[pairwise]], [shifting] and [smoothing_length] sections.
#include "case/toml_table.hpp"

namespace porosph {

// Within [physics] (before pt.finish()).
void read_multiphase_physics(TomlTable& pt, CaseConfig& c);

// The top-level sections; needs the phases and wall groups already read.
void read_multiphase_sections(TomlTable& top, CaseConfig& c);

}  // namespace porosph
