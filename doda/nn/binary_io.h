#pragma once
/// @file
/// The little pieces of the project's binary files (model files, training
/// checkpoints): little-endian values appended to a byte string, and the
/// CRC-32 (ISO-HDLC, zlib's: ~10x faster than Boost's, and every agent
/// checks the model it loads) that closes each file.

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace atc::nn {

template <typename T>
void put(std::string& out, T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));  // little-endian host (x86-64)
  out.append(bytes, sizeof(T));
}

inline std::uint32_t crc32(const char* data, std::size_t n) {
  return static_cast<std::uint32_t>(::crc32_z(0UL, reinterpret_cast<const Bytef*>(data), n));
}

}  // namespace atc::nn
