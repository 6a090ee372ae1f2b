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

/// Writes `content` to `path` (created or truncated) and flushes it to disk,
/// not atomically: for files in a private directory that is committed as a
/// whole. Throws std::system_error naming the path, with the system's error
/// code (EFBIG, ENOSPC, ...).
void write_file_synced(const std::string& path, std::string_view content);

/// Flushes a directory's entries (files created, renamed or removed in it)
/// to disk. Best effort: an error is ignored.
void sync_directory(const std::string& dir);

/// Reads a whole file. Throws std::runtime_error naming the path.
std::string read_file(const std::string& path);

}  // namespace atc
