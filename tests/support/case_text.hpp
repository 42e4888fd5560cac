#pragma once
// Helpers for tests that feed case.toml text to the reader: edit a case, read it, expect an error.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case/case_config.hpp"
#include "support/test_support.hpp"

namespace porosph::test {

// s with the first occurrence of `from` replaced by `to` (which must exist: else the test is wrong).
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the case";
  return s.replace(at, from.size(), to);
}

// Reads the text as a case and returns the error message ("" if it was accepted).
inline std::string error_of(const std::string& text) {
  TempDir dir("case");
  dir.write("case.toml", text);
  try {
    read_case(dir.path());
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

// The text is refused with a message naming case.toml and containing every part.
inline void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  const std::string msg = error_of(text);
  ASSERT_FALSE(msg.empty()) << "accepted:\n" << text;
  EXPECT_NE(msg.find("case.toml"), std::string::npos) << msg;
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' missing from:\n" << msg;
}

}  // namespace porosph::test
