#pragma once
/// @file
/// An output directory checked before any work is done: a run that cannot
/// write its results must fail at once, not after its simulations.

#include <string>
#include <string_view>

namespace atc {

/// Creates `dir` (and its parents) if missing, and checks that it is a
/// directory this process may write into. Throws std::invalid_argument
/// naming `option` (e.g. "--out"), the path and the reason.
void prepare_output_dir(const std::string& dir, std::string_view option);

}  // namespace atc
