#include "sph_frame.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/io_error.hpp"

namespace porosph::foam {

namespace fs = std::filesystem;

namespace {
// Value of attribute `name` inside the tag text, or nullopt.
std::optional<std::string> attribute(const std::string& tag, const std::string& name) {
  const size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return std::nullopt;
  const size_t start = at + name.size() + 3;
  const size_t end = tag.find('"', start);
  if (end == std::string::npos) return std::nullopt;
  return tag.substr(start, end - start);
}
}  // namespace

std::vector<std::pair<double, std::string>> read_pvd(const fs::path& pvd) {
  std::ifstream in(pvd);
  if (!in) throw IoError(pvd.string() + ": cannot open series file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find("<Collection") == std::string::npos) throw IoError(pvd.string() + ": not a .pvd collection");
  std::vector<std::pair<double, std::string>> out;
  for (size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
    const size_t end = text.find('>', at);
    if (end == std::string::npos) throw IoError(pvd.string() + ": unterminated <DataSet>");
    const std::string tag = text.substr(at, end - at);
    const auto t = attribute(tag, "timestep");
    const auto file = attribute(tag, "file");
    if (!t || !file) throw IoError(pvd.string() + ": a <DataSet> lacks timestep or file");
    double v = 0;
    const auto r = std::from_chars(t->data(), t->data() + t->size(), v);
    if (r.ec != std::errc() || !std::isfinite(v)) throw IoError(pvd.string() + ": bad timestep '" + *t + "'");
    out.emplace_back(v, *file);
  }
  if (out.empty()) throw IoError(pvd.string() + ": the series lists no output");
  return out;
}

SphFrame load_sph_frame(const fs::path& source, std::optional<double> time) {
  SphFrame f;
  if (source.extension() == ".vtu") {
    f.file = source;
    f.data = read_vtu(source);
    if (time) {
      f.time = *time;
      return f;
    }
    // The time of a lone output file is in the series.pvd next to it.
    const fs::path pvd = source.parent_path() / "series.pvd";
    if (fs::exists(pvd)) {
      const auto series = read_pvd(pvd);
      for (size_t k = 0; k < series.size(); ++k)
        if (fs::path(series[k].second).filename() == source.filename()) {
          f.time = series[k].first;
          f.index = static_cast<long>(k);
          return f;
        }
    }
    throw IoError(source.string() + ": its time is not listed in a series.pvd beside it; give it with --time");
  }
  const fs::path pvd = fs::is_directory(source) ? source / "series.pvd" : source;
  const auto series = read_pvd(pvd);
  long pick = static_cast<long>(series.size()) - 1;
  if (time) {
    pick = -1;
    for (size_t k = 0; k < series.size(); ++k)
      if (std::fabs(series[k].first - *time) <= 1e-9 * std::max(1.0, std::fabs(*time))) pick = static_cast<long>(k);
    if (pick < 0) {
      std::string list;
      for (const auto& [t, name] : series) list += (list.empty() ? "" : ", ") + std::to_string(t);
      throw IoError(pvd.string() + ": no output at time " + std::to_string(*time) + " (the series holds " + list + ")");
    }
  }
  f.index = pick;
  f.time = series[pick].first;
  f.file = pvd.parent_path() / series[pick].second;
  f.data = read_vtu(f.file);
  return f;
}

}  // namespace porosph::foam
