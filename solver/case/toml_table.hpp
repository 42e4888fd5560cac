#pragma once
// A view of one TOML table that remembers which keys were read, so that any key left over is reported
// as unknown, and that turns every problem into a CaseError naming the file, line and key.
#include <set>
#include <string>
#include <vector>

#include <toml.hpp>

#include "case/case_config.hpp"

namespace porosph {

class TomlTable {
 public:
  TomlTable(const toml::value& v, std::string path, std::string file);

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  bool is_table(const std::string& key) const;  // has(key) and its value is a table
  std::vector<std::string> keys() const;        // every key of this table, sorted
  std::string where() const;                    // "file:line" of this table

  double number(const std::string& key);  // integers are accepted as numbers; NaN/Inf are refused
  double number_or(const std::string& key, double fallback);
  int integer_or(const std::string& key, int fallback);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  std::vector<double> numbers(const std::string& key, size_t count);  // count 0: any length
  std::vector<std::string> strings(const std::string& key);
  TomlTable table(const std::string& key);
  std::vector<TomlTable> tables(const std::string& key);  // array of tables ([[key]])

  // Errors about a key's value (points at it) or about the table itself.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_table(const std::string& message) const;
  void finish() const;  // unknown keys are errors

 private:
  const toml::value& get(const std::string& key);
  std::string full(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const toml::value* v_;
  std::string path_, file_;
  std::set<std::string> used_;
};

}  // namespace porosph
