#pragma once
#include <stdexcept>

namespace porosph {

// A file could not be read or written; the message names the file.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace porosph
