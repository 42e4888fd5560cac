#include "case/toml_table.hpp"

#include <algorithm>
#include <cmath>

namespace porosph {

TomlTable::TomlTable(const toml::value& v, std::string path, std::string file)
    : v_(&v), path_(std::move(path)), file_(std::move(file)) {
  if (!v.is_table()) fail_table("expected a table");
}

bool TomlTable::has(const std::string& key) const { return v_->as_table().count(key) != 0; }

bool TomlTable::is_table(const std::string& key) const { return has(key) && v_->as_table().at(key).is_table(); }

std::vector<std::string> TomlTable::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : v_->as_table()) out.push_back(kv.first);
  std::sort(out.begin(), out.end());  // toml11's tables are unordered: keep messages deterministic
  return out;
}

std::string TomlTable::where() const { return file_ + ":" + std::to_string(v_->location().line()); }

const toml::value& TomlTable::get(const std::string& key) {
  if (!has(key)) fail_table("missing required key '" + full(key) + "'");
  used_.insert(key);
  return v_->as_table().at(key);
}

void TomlTable::fail(const std::string& key, const std::string& message) const {
  const std::string head = file_ + ": " + full(key) + ": " + message;
  if (has(key)) throw CaseError(toml::format_error(head, v_->as_table().at(key), "here"));
  throw CaseError(head);
}

void TomlTable::fail_table(const std::string& message) const {
  const std::string head =
      file_ + ": " + (path_.empty() ? std::string("top level") : "[" + path_ + "]") + ": " + message;
  throw CaseError(toml::format_error(head, *v_, "in this table"));
}

static double as_number(const toml::value& v, bool& ok) {
  ok = true;
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  ok = false;
  return 0;
}

double TomlTable::number(const std::string& key) {
  bool ok;
  const double x = as_number(get(key), ok);
  if (!ok) fail(key, "expected a number");
  if (!std::isfinite(x)) fail(key, "must be a finite number");
  return x;
}

double TomlTable::number_or(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

int TomlTable::integer_or(const std::string& key, int fallback) {
  if (!has(key)) return fallback;
  const auto& v = get(key);
  if (!v.is_integer()) fail(key, "expected an integer");
  return static_cast<int>(v.as_integer());
}

bool TomlTable::boolean_or(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const auto& v = get(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.as_boolean();
}

std::string TomlTable::string(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.as_string().str;
}

std::string TomlTable::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

std::vector<double> TomlTable::numbers(const std::string& key, size_t count) {
  const auto& v = get(key);
  if (!v.is_array()) fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : v.as_array()) {
    bool ok;
    const double x = as_number(e, ok);
    if (!ok) fail(key, "expected an array of numbers");
    if (!std::isfinite(x)) fail(key, "every entry must be a finite number");
    out.push_back(x);
  }
  if (count && out.size() != count)
    fail(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(out.size()));
  return out;
}

std::vector<std::string> TomlTable::strings(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_array()) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_string()) fail(key, "expected an array of strings");
    out.push_back(e.as_string().str);
  }
  return out;
}

TomlTable TomlTable::table(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_table()) fail(key, "expected a table");
  return TomlTable(v, full(key), file_);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_array()) fail(key, "expected an array of tables ([[" + full(key) + "]])");
  std::vector<TomlTable> out;
  const auto& arr = v.as_array();
  for (size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_table()) fail(key, "expected an array of tables ([[" + full(key) + "]])");
    out.emplace_back(arr[i], full(key) + "[" + std::to_string(i) + "]", file_);
  }
  return out;
}

void TomlTable::finish() const {
  for (const auto& [k, val] : v_->as_table()) {
    if (used_.count(k)) continue;
    const std::string head = file_ + ": unknown key '" + full(k) + "'";
    throw CaseError(toml::format_error(head, val, "not a key PoroSPH knows here (misspelt?)"));
  }
}

}  // namespace porosph
