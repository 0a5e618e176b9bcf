// Helpers for the io tests: raw file bytes and "this call throws InputError naming this file and
// problem".
#pragma once

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/frame.h"

namespace urbanmvs::io {

// Frame i of a made-up 6x4 recording: 0.5 m apart along z, every pixel `value`.
inline Frame MadeUpFrame(int i, int channels, uint8_t value) {
  Frame f;
  f.index = i;
  f.camera.width = 6;
  f.camera.height = 4;
  f.camera.fx = f.camera.fy = 5;
  f.camera.cx = 2.5;
  f.camera.cy = 1.5;
  f.T_world_camera.translation() = Eigen::Vector3d(0, 0, 0.5 * i);
  f.image = ImageU8(6, 4, channels, value);
  return f;
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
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

}  // namespace urbanmvs::io
