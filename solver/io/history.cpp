#include "io/history.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph {

HistoryWriter::HistoryWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                             uint64_t resume_after_step)
    : path_(path), ncol_(columns.size()) {
  std::string head;
  for (size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += "\n";
  if (resume_after_step != kFresh) {
    // Rows the interrupted run wrote after its checkpoint would be written again: drop them.
    std::ifstream in(path);
    std::string kept = head, line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const size_t comma = line.find(',');
      if (comma == std::string::npos || line.back() == ',') break;  // a torn last line
      uint64_t step = 0;
      try {
        step = static_cast<uint64_t>(std::stod(line.substr(comma + 1)));
      } catch (const std::exception&) {
        break;
      }
      if (step > resume_after_step) break;
      kept += line + "\n";
    }
    write_file_atomically(path, [&](std::string& out) { out = kept; });
    f_ = std::fopen(path.c_str(), "a");
    if (!f_) throw IoError("cannot append to '" + path.string() + "': " + std::strerror(errno));
    return;
  }
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw IoError("cannot create '" + path.string() + "': " + std::strerror(errno));
  if (std::fputs(head.c_str(), f_) < 0 || std::fflush(f_) != 0)
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(errno));
}

HistoryWriter::~HistoryWriter() {
  if (f_) std::fclose(f_);
}

void HistoryWriter::write(const std::vector<double>& values) {
  std::string line;
  char buf[40];
  for (size_t i = 0; i < values.size() && i < ncol_; ++i) {
    std::snprintf(buf, sizeof buf, "%s%.10g", i ? "," : "", values[i]);
    line += buf;
  }
  line += "\n";
  if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
    throw IoError("cannot write '" + path_.string() + "': " + std::strerror(errno));
}

}  // namespace porosph
