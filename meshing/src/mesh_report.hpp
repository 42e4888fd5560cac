#pragma once
// Texts made from a MeshReport: the terminal summary, summary.json (for scripts), and
// case-snippet.toml (the [domain], [particles], [[fluid]] and [[wall]] entries a case needs).
#include <string>

#include "mesh_command.hpp"

namespace porosph::meshing {

std::string summary_text(const MeshReport& r, const std::filesystem::path& out_dir);
std::string summary_json(const MeshReport& r);
std::string case_snippet(const MeshReport& r);

}  // namespace porosph::meshing
