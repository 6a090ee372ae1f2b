#pragma once
/// @file
/// Model files: a trained D2MAV-A network with what is needed to trust it.
///
///   "ATCD2MAV"            8 bytes, magic
///   format version        u32 little-endian (kModelFormatVersion)
///   header length         u32
///   header                JSON: architecture, dropout, observation settings,
///                         normalisation constants of the training sector,
///                         training case, seed, episodes, source revision, score
///   parameter count       u64
///   parameters            float32 little-endian, the flat vector of parameters.h
///   CRC-32                u32 of every byte before it
///
/// Loading checks all of it and refuses a truncated, corrupted or mismatched
/// file with a ModelError saying which.

#include <cstdint>
#include <stdexcept>
#include <string>

#include "airspace_sim/observation/observation.h"
#include "doda/nn/parameters.h"

namespace atc::nn {

inline constexpr std::uint32_t kModelFormatVersion = 1;

struct ModelInfo {
  std::string architecture = architecture_name();
  double dropout_p = kDefaultDropout;
  ObservationConfig observation;
  // Normalisation constants of the training sector, for the record: at
  // execution every sector normalises by its own longest route, as the
  // original agent does.
  double max_route_nm = 0.0;
  double tas_min_mps = 0.0;
  double tas_max_mps = 0.0;
  double los_nm = 0.0;
  std::string training_case;
  std::string training_density;
  std::uint64_t training_seed = 0;
  long episodes = 0;                  // episodes trained when this model was kept
  double rolling_mean_score = 0.0;    // the selection criterion
  int rolling_window = 0;
  int threads = 0;
  std::string source_revision;        // git revision of the trainer's source
  std::string notes;
};

struct Model {
  ModelInfo info;
  Parameters<float> parameters;
  std::uint32_t checksum = 0;  // CRC-32 of the file as loaded (0 for a model not read from a file)
};

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes `model` atomically. Throws std::runtime_error naming the path.
void save_model(const std::string& path, const Model& model);

/// Reads and checks a model file. Throws ModelError naming the path and
/// what is wrong (not a model file, other version, truncated, checksum
/// mismatch, other architecture).
Model load_model(const std::string& path);

/// Eight hex digits of the file's CRC, to name a model in summaries.
std::string model_id(const std::string& path);
/// The same for a loaded model (its file is not read again).
std::string model_id(const Model& model);

/// The shipped model, trained on case A.
std::string default_model_path();

}  // namespace atc::nn
