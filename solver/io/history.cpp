#include "io/history.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/atomic_file.hpp"
#include "io/io_error.hpp"

namespace porosph {

std::FILE* open_csv(const std::filesystem::path& path, const std::string& head,
                    const std::function<bool(const std::string& row)>& keep) {
  if (keep) {
    std::ifstream in(path);
    std::string kept = head, line;
    std::getline(in, line);
    // getline reaching the end of the file: a last line without its newline, torn by the interruption
    while (std::getline(in, line) && !in.eof() && keep(line)) kept += line + "\n";
    write_file_atomically(path, [&](std::string& out) { out = kept; });
    std::FILE* f = std::fopen(path.c_str(), "a");
    if (!f) throw IoError("cannot append to '" + path.string() + "': " + std::strerror(errno));
    return f;
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw IoError("cannot create '" + path.string() + "': " + std::strerror(errno));
  if (std::fputs(head.c_str(), f) < 0 || std::fflush(f) != 0) {
    std::fclose(f);
    throw IoError("cannot write '" + path.string() + "': " + std::strerror(errno));
  }
  return f;
}

HistoryWriter::HistoryWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                             uint64_t resume_after_step)
    : path_(path), ncol_(columns.size()) {
  std::string head;
  for (size_t i = 0; i < columns.size(); ++i) head += (i ? "," : "") + columns[i];
  head += "\n";
  if (resume_after_step == kFresh) {
    f_ = open_csv(path, head);
    return;
  }
  // Rows the interrupted run wrote after its checkpoint would be written again: drop them.
  f_ = open_csv(path, head, [&](const std::string& line) {
    const size_t comma = line.find(',');
    if (comma == std::string::npos || line.back() == ',') return false;  // a torn line
    try {
      return static_cast<uint64_t>(std::stod(line.substr(comma + 1))) <= resume_after_step;
    } catch (const std::exception&) {
      return false;
    }
  });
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
