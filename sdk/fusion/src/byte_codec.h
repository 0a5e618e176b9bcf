// Little helpers to encode the fusion state as bytes (native little-endian PODs, the only layout
// the SDK runs on) and decode it with bounds checks.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "urbanmvs/core/error.h"

namespace urbanmvs::fusion::internal {

class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <typename T>
  void PutArray(const T* values, size_t count) {
    static_assert(std::is_trivially_copyable_v<T>);
    Put<uint64_t>(count);
    bytes_.append(reinterpret_cast<const char*>(values), count * sizeof(T));
  }
  void PutString(const std::string& s) { PutArray(s.data(), s.size()); }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

// Every read past the end throws InputError(source, "truncated ...").
class ByteReader {
 public:
  ByteReader(const char* data, size_t size, std::string source)
      : data_(data), size_(size), source_(std::move(source)) {}

  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    Require(sizeof(T));
    T value;
    std::memcpy(&value, data_ + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  // An array of exactly `expected` elements (InputError otherwise).
  template <typename T>
  void GetArray(T* values, size_t expected) {
    const uint64_t count = Get<uint64_t>();
    if (count != expected) {
      throw InputError(source_, "corrupt: an array holds " + std::to_string(count) +
                                    " elements, expected " + std::to_string(expected));
    }
    Require(count * sizeof(T));
    std::memcpy(values, data_ + offset_, count * sizeof(T));
    offset_ += count * sizeof(T);
  }
  std::string GetString(size_t max_size) {
    const uint64_t count = Get<uint64_t>();
    if (count > max_size) throw InputError(source_, "corrupt: a string is too long");
    Require(count);
    std::string s(data_ + offset_, count);
    offset_ += count;
    return s;
  }
  size_t offset() const { return offset_; }
  size_t remaining() const { return size_ - offset_; }
  const std::string& source() const { return source_; }

 private:
  void Require(uint64_t n) const {
    if (n > size_ - offset_) {
      throw InputError(source_, "truncated: " + std::to_string(size_) +
                                    " bytes, more needed at offset " + std::to_string(offset_));
    }
  }

  const char* data_;
  size_t size_;
  std::string source_;
  size_t offset_ = 0;
};

// FNV-1a, 64 bits: detects a damaged state blob.
inline uint64_t Fnv1a64(const char* data, size_t size) {
  uint64_t h = 1469598103934665603ull;
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace urbanmvs::fusion::internal
