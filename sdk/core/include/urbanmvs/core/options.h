// Helpers for Options::Check(std::string* error): each failed check names the field and the broken
// constraint, e.g. "num_photo_iterations: must be >= 0 (is -1)". Check() never throws; it returns
// false and fills *error.
#pragma once

#include <sstream>
#include <string>

namespace urbanmvs::internal {

template <typename T>
std::string OptionValueToString(const T& value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

}  // namespace urbanmvs::internal

#define URBANMVS_OPTION_FAIL_(field, what)                             \
  do {                                                                 \
    if (error != nullptr) {                                            \
      *error = std::string(#field) + ": " + (what) + " (is " +         \
               ::urbanmvs::internal::OptionValueToString(field) + ")"; \
    }                                                                  \
    return false;                                                      \
  } while (0)

#define URBANMVS_CHECK_OPTION_OP_(field, op, bound)                                       \
  do {                                                                                    \
    if (!((field)op(bound))) {                                                            \
      URBANMVS_OPTION_FAIL_(field, std::string("must be " #op " ") +                      \
                                       ::urbanmvs::internal::OptionValueToString(bound)); \
    }                                                                                     \
  } while (0)

#define URBANMVS_CHECK_OPTION_GT(field, bound) URBANMVS_CHECK_OPTION_OP_(field, >, bound)
#define URBANMVS_CHECK_OPTION_GE(field, bound) URBANMVS_CHECK_OPTION_OP_(field, >=, bound)
#define URBANMVS_CHECK_OPTION_LT(field, bound) URBANMVS_CHECK_OPTION_OP_(field, <, bound)
#define URBANMVS_CHECK_OPTION_LE(field, bound) URBANMVS_CHECK_OPTION_OP_(field, <=, bound)
// A named constraint that is not a simple comparison, e.g. (min_depth < max_depth).
#define URBANMVS_CHECK_OPTION(cond, field, what)     \
  do {                                               \
    if (!(cond)) URBANMVS_OPTION_FAIL_(field, what); \
  } while (0)
