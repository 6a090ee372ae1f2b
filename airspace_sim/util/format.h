#pragma once
/// @file
/// printf-style formatting into a std::string of any length (this
/// toolchain's libstdc++ 12 has no std::format). For log lines, file names
/// and fixed-precision numbers in result files.

#include <cstdio>
#include <string>

namespace atc {

template <typename... Args>
std::string fmt(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return {};
  std::string out(static_cast<std::size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

}  // namespace atc
