#pragma once

#include <stdexcept>
#include <string>

namespace slamsim::core {

// Raised when a file cannot be read or written; the message names the path.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `contents` to `path` through a temporary file in the same directory and a rename, so
// a reader never sees a half-written file and a crash leaves the old file (or none) behind.
void writeFileAtomically(const std::string& path, const std::string& contents);

// Reads a whole file; throws IoError naming the path when it cannot.
std::string readFile(const std::string& path);

}  // namespace slamsim::core
