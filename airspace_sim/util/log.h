#pragma once
/// @file
/// One-line log messages on stderr: "<wall s> <component>: <message>". The
/// processes of a run log through it; the supervisor collects their stderr.

#include <string>

namespace atc {

/// Writes one line (a single write(2), so lines of processes sharing a log
/// file do not interleave).
void log_line(const std::string& component, const std::string& message);

}  // namespace atc
