#pragma once
// history.csv: one complete line per record (written with a single write and flushed), so a run that
// dies leaves a file whose every line parses.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace porosph {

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
