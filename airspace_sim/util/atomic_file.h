#pragma once
/// @file
/// Files that are either absent, or complete: content is written to a
/// temporary file beside the target, flushed to disk, then renamed over it.

#include <string>
#include <string_view>

namespace atc {

/// Writes `content` to `path` atomically. Throws std::runtime_error naming
/// the path and the system error.
void write_file_atomically(const std::string& path, std::string_view content);

/// Reads a whole file. Throws std::runtime_error naming the path.
std::string read_file(const std::string& path);

}  // namespace atc
