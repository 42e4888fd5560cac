#pragma once
// The transport parts of case.toml: [[species]], [[reactions]], the concentration tables of regions and
// [[output.line]] probes (docs/case-file.md). Used by read_case; every key is checked like the rest.
#include "case/case_config.hpp"
#include "case/toml_table.hpp"

namespace porosph {

// [[species]] and [[reactions]] of the top table into c.physics.transport (after [[phases]] are read).
void read_species(TomlTable& top, CaseConfig& c);

// A region's `concentration = { NAME = value, ... }`: one value per species, 0 for those not named;
// named (if given) gets the mask of the species the table names.
std::vector<double> read_concentration(TomlTable& region, const CaseConfig& c, uint32_t* named = nullptr);

// [[output.line]] entries of the [output] table.
void read_line_probes(TomlTable& output, CaseConfig& c);

}  // namespace porosph
