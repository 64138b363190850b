#pragma once

#include <string>

namespace slamsim::core {

// printf's formatting into a string of any length: one row of a CSV or text file, with the
// exact digits its format documents.
std::string formatRow(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace slamsim::core
