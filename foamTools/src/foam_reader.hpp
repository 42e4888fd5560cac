#pragma once
// Reader for OpenFOAM ASCII files: the FoamFile header, comments, and the list forms the polyMesh files
// use ("N ( ... )", "N{value}", faces as "k(a b c)"). Every error names the file and the line.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace porosph::foam {

using Vec3 = std::array<double, 3>;

class FoamReader {
 public:
  // Reads the whole file and its FoamFile header; IoError when it is missing, binary or compressed.
  explicit FoamReader(const std::filesystem::path& path);

  const std::map<std::string, std::string>& header() const { return header_; }
  std::string header_value(const std::string& key) const;  // "" when absent

  bool at_end();
  char peek_char();     // next significant character (after blanks and comments), 0 at the end
  void expect(char c);  // the next significant character must be c
  std::string word();   // a word, number or quoted string (quotes removed)
  int64_t label();      // an integer >= 0
  double scalar();      // a finite number
  Vec3 vector();        // (x y z)
  size_t list_size();   // the count in front of a list
  void skip_value();    // one value: a word, or a balanced (...), {...} or [...] group

  std::vector<int64_t> label_list();
  std::vector<Vec3> vector_list();

  // "N ( e0 e1 ... )" or "N{e}" with the entries read by read_one.
  template <class T, class F>
  std::vector<T> list_of(F read_one) {
    const size_t n = list_size();
    if (peek_char() == '{') {
      expect('{');
      const T v = read_one();
      expect('}');
      return std::vector<T>(n, v);
    }
    std::vector<T> out;
    out.reserve(n);
    expect('(');
    for (size_t i = 0; i < n; ++i) {
      if (peek_char() == ')') fail("list has " + std::to_string(i) + " entries, its size says " + std::to_string(n));
      out.push_back(read_one());
    }
    if (peek_char() != ')') fail("list has more entries than its size " + std::to_string(n));
    expect(')');
    return out;
  }

  [[noreturn]] void fail(const std::string& why) const;
  const std::string& file() const { return file_; }

 private:
  void skip_blanks();
  std::string file_;
  std::string text_;
  size_t pos_ = 0;
  int line_ = 1;
  std::map<std::string, std::string> header_;
};

}  // namespace porosph::foam
