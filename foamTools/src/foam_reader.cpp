#include "foam_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "io/io_error.hpp"

namespace porosph::foam {

namespace {
bool is_delimiter(char c) {
  return c == '(' || c == ')' || c == '{' || c == '}' || c == ';' || c == '[' || c == ']' || c == '"';
}
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
}  // namespace

FoamReader::FoamReader(const std::filesystem::path& path) : file_(path.string()) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::filesystem::path gz = path;
    gz += ".gz";
    if (std::filesystem::exists(gz))
      throw IoError(gz.string() +
                    ": compressed OpenFOAM files are not supported (set writeCompression off and run "
                    "foamFormatConvert)");
    throw IoError(file_ + ": cannot open");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  text_ = ss.str();

  skip_blanks();
  if (text_.compare(pos_, 8, "FoamFile") != 0) fail("no FoamFile header");
  pos_ += 8;
  expect('{');
  while (peek_char() != '}') {
    if (at_end()) fail("FoamFile header is not closed");
    const std::string key = word();
    std::string value;
    while (peek_char() != ';') {
      if (at_end() || peek_char() == '}') fail("FoamFile entry '" + key + "' has no ';'");
      if (!value.empty()) value += ' ';
      value += word();
    }
    expect(';');
    header_[key] = value;
  }
  expect('}');
  const std::string format = header_value("format");
  if (format != "ascii")
    fail("format is '" + format + "': only ascii is supported (writeFormat ascii, then foamFormatConvert)");
}

std::string FoamReader::header_value(const std::string& key) const {
  const auto it = header_.find(key);
  return it == header_.end() ? "" : it->second;
}

void FoamReader::fail(const std::string& why) const { throw IoError(file_ + ":" + std::to_string(line_) + ": " + why); }

void FoamReader::skip_blanks() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_blank(c)) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      const size_t close = text_.find("*/", pos_ + 2);
      if (close == std::string::npos) fail("comment is not closed");
      for (size_t k = pos_; k < close; ++k) line_ += text_[k] == '\n';
      pos_ = close + 2;
    } else {
      return;
    }
  }
}

bool FoamReader::at_end() {
  skip_blanks();
  return pos_ >= text_.size();
}

char FoamReader::peek_char() {
  skip_blanks();
  return pos_ < text_.size() ? text_[pos_] : '\0';
}

void FoamReader::expect(char c) {
  const char got = peek_char();
  if (got != c) {
    if (got == '\0') fail(std::string("unexpected end of file, expected '") + c + "'");
    fail(std::string("expected '") + c + "', found '" + got + "'");
  }
  ++pos_;
}

std::string FoamReader::word() {
  skip_blanks();
  if (pos_ >= text_.size()) fail("unexpected end of file");
  if (text_[pos_] == '"') {
    const size_t close = text_.find('"', pos_ + 1);
    if (close == std::string::npos) fail("string is not closed");
    std::string s = text_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return s;
  }
  const size_t start = pos_;
  while (pos_ < text_.size() && !is_blank(text_[pos_]) && !is_delimiter(text_[pos_])) ++pos_;
  if (pos_ == start) fail(std::string("expected a word or number, found '") + text_[pos_] + "'");
  return text_.substr(start, pos_ - start);
}

int64_t FoamReader::label() {
  const std::string w = word();
  int64_t v = 0;
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  if (r.ec != std::errc() || r.ptr != w.data() + w.size() || v < 0)
    fail("expected a label (integer >= 0), found '" + w + "'");
  return v;
}

double FoamReader::scalar() {
  const std::string w = word();
  double v = 0;
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  if (r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(v))
    fail("expected a finite number, found '" + w + "'");
  return v;
}

Vec3 FoamReader::vector() {
  expect('(');
  Vec3 v{scalar(), scalar(), scalar()};
  expect(')');
  return v;
}

size_t FoamReader::list_size() { return static_cast<size_t>(label()); }

void FoamReader::skip_value() {
  const char c = peek_char();
  if (c == '(' || c == '{' || c == '[') {
    const char close = c == '(' ? ')' : c == '{' ? '}' : ']';
    ++pos_;
    while (peek_char() != close) {
      if (at_end()) fail(std::string("'") + c + "' is not closed");
      if (peek_char() == ';') {
        ++pos_;
        continue;
      }
      skip_value();
    }
    ++pos_;
  } else {
    word();
  }
}

std::vector<int64_t> FoamReader::label_list() {
  return list_of<int64_t>([this] { return label(); });
}

std::vector<Vec3> FoamReader::vector_list() {
  return list_of<Vec3>([this] { return vector(); });
}

}  // namespace porosph::foam
