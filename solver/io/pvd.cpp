#include "io/pvd.hpp"

#include <cstdio>

#include "io/atomic_file.hpp"

namespace porosph {

void PvdSeries::add(double time, const std::string& file_name) {
  entries_.emplace_back(time, file_name);
  write();
}

void PvdSeries::restore(const std::vector<std::pair<double, std::string>>& entries) {
  entries_ = entries;
  write();
}

void PvdSeries::write() const {
  write_file_atomically(path_, [&](std::string& out) {
    out =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    char line[512];
    for (const auto& [t, f] : entries_) {
      std::snprintf(line, sizeof line, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"%s\"/>\n", t,
                    f.c_str());
      out += line;
    }
    out += "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace porosph
