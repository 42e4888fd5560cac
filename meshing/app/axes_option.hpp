#pragma once
// "x,y", "xyz", "none" -> flags per axis, for the --periodic options.
#include <stdexcept>
#include <string>

namespace porosph::meshing {

inline void parse_axes(const std::string& text, int dim, bool out[3]) {
  out[0] = out[1] = out[2] = false;
  if (text == "none" || text.empty()) return;
  for (char c : text) {
    if (c == ',' || c == ' ') continue;
    const int d = c - 'x';
    if (d < 0 || d >= dim)
      throw std::invalid_argument("'" + text + "': axes are x, y" + (dim == 3 ? ", z" : "") + " or none");
    out[d] = true;
  }
}

}  // namespace porosph::meshing
