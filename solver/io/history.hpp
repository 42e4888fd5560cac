#pragma once
// history.csv: one complete line per record (written with a single write and flushed), so a run that
// dies leaves a file whose every line parses.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace porosph {

// A CSV file opened for appending rows after `head` (one line, ending in a newline). Without `keep`: a new
// file. With it (a restarted run): the existing file's complete rows, in order, while keep(row) says so,
// the rest (rows the interrupted run wrote after its checkpoint, a torn last line) dropped.
std::FILE* open_csv(const std::filesystem::path& path, const std::string& head,
                    const std::function<bool(const std::string& row)>& keep = {});

class HistoryWriter {
 public:
  static constexpr uint64_t kFresh = ~uint64_t(0);
  // resume_after_step != kFresh: keep the existing file's rows up to that step (a restarted run), else
  // start a new file.
  HistoryWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                uint64_t resume_after_step = kFresh);
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  void write(const std::vector<double>& values);

 private:
  std::filesystem::path path_;
  std::FILE* f_ = nullptr;
  size_t ncol_;
};

}  // namespace porosph
