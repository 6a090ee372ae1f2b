#pragma once
/// @file
/// printf-style formatting into a std::string of any length (this
/// toolchain's libstdc++ 12 has no std::format). For log lines, file names
/// and fixed-precision numbers in result files. The format attribute makes
/// the compiler check every call's arguments against its format string
/// (-Wformat, an error with ATC_WERROR).

#include <string>

namespace atc {

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace atc
