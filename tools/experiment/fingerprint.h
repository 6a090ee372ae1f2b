#pragma once
/// @file
/// A cell's fingerprint: what changes its numbers, and only that, so that a
/// cell made on another machine is reused when its numbers would come out
/// the same and recomputed (or, without --update, left alone) when not.
///
/// Changes the numbers: the cell (case, density, profile, policy), the
/// simulations and seeds, the runtime, trajectories, the model (its hash)
/// and DODA settings of a learned policy, the revision of the numerical
/// code (kNumericsRevision), and the ISA level for the learned policies
/// only (the network's kernels take other instructions on AVX-512 than on
/// AVX2; the physics is built with -ffp-contract=off and gives the same
/// bits on every level, results/README.md "Across ISA levels").
/// Does not: the machine, paths, the program's version, the build's ISA
/// level for a non-learned policy. Those go to "made_with" beside it.

#include <nlohmann/json.hpp>
#include <string>

#include "tools/experiment/experiment_spec.h"

namespace atc {

/// The revision of the code that computes the numbers (simulation core,
/// surveillance, network, DODA). Bump it with any change that alters a
/// result; `atc_experiment --verify` finds a change that was not bumped.
/// Cells written before it existed read as revision 1.
inline constexpr int kNumericsRevision = 1;

/// Whether the numbers of `policy` depend on the ISA level.
bool isa_matters(const std::string& policy);

/// The fingerprint of `cell` in `spec`, `model_id` the hash of the model.
nlohmann::ordered_json numbers_fingerprint(const ExperimentSpec& spec, const Cell& cell, const std::string& model_id);

/// What is recorded beside the fingerprint and does not change the numbers.
nlohmann::ordered_json made_with();

/// "" if the fingerprint stored in a cell.json (this format or the older
/// one, which named the ISA level of every cell and no revision) equals
/// `now`; else the differing keys, "isa: x86-64-v4 there, x86-64-v3 here".
std::string fingerprint_differences(const std::string& stored, const nlohmann::ordered_json& now);

/// The ISA level a cell.json's text records ("" if none).
std::string recorded_isa(const std::string& cell_json);

}  // namespace atc
