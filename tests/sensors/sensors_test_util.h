// Helpers of the sensors tests: files in temporary folders and "this call throws InputError naming
// the file and the problem".
#pragma once

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"

namespace urbanmvs::sensors::testing {

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Expects `fn` to throw InputError whose message contains `path` and `problem`
// (URBANMVS_PRINT_ERRORS=1 prints each message, to review their wording).
inline void ExpectInputError(const std::function<void()>& fn, const std::string& path,
                             const std::string& problem) {
  try {
    fn();
    ADD_FAILURE() << "no InputError thrown (expected '" << problem << "' for " << path << ")";
  } catch (const InputError& e) {
    const std::string message = e.what();
    if (std::getenv("URBANMVS_PRINT_ERRORS")) std::cout << "  error: " << message << "\n";
    EXPECT_NE(message.find(path), std::string::npos)
        << "message does not name the file: " << message;
    EXPECT_NE(message.find(problem), std::string::npos)
        << "message does not say '" << problem << "': " << message;
  }
}

}  // namespace urbanmvs::sensors::testing
