// The little JSON the reports need: escaped strings and numbers that read back exactly. Not a
// general writer.
#pragma once

#include <string>

namespace urbanmvs::eval::internal {

// "..." with the escapes JSON requires (quote, backslash, control characters as \uXXXX).
std::string JsonString(const std::string& s);
// Shortest text that reads back as the same double; NaN and infinities, which JSON lacks, become
// null.
std::string JsonNumber(double x);

}  // namespace urbanmvs::eval::internal
