#include "io/history.hpp"

#include <cerrno>
#include <cstring>

#include "io/io_error.hpp"

namespace porosph {

HistoryWriter::HistoryWriter(const std::filesystem::path& path, const std::vector<std::string>& columns)
    : path_(path), ncol_(columns.size()) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw IoError("cannot create '" + path.string() + "': " + std::strerror(errno));
  std::string head;
  for (size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += "\n";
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
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? "," : "", values[i]);
    line += buf;
  }
  line += "\n";
  if (std::fwrite(line.data(), 1, line.size(), f_) != line.size() || std::fflush(f_) != 0)
    throw IoError("cannot write '" + path_.string() + "': " + std::strerror(errno));
}

}  // namespace porosph
