#include "doda/nn/model_file.h"

#include <zlib.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>

#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/mapped_file.h"
#include "doda/nn/binary_io.h"
#include "airspace_sim/util/data_dir.h"

namespace atc::nn {
namespace {

constexpr char kMagic[8] = {'A', 'T', 'C', 'D', '2', 'M', 'A', 'V'};

nlohmann::ordered_json to_json(const ModelInfo& m) {
  nlohmann::ordered_json j;
  j["architecture"] = m.architecture;
  j["parameter_count"] = kParameterCount;
  j["dropout_p"] = m.dropout_p;
  j["observation"] = {{"max_intruders", m.observation.max_intruders},
                      {"range_m", m.observation.range_m},
                      {"same_route_ahead", m.observation.same_route_ahead},
                      {"same_route_behind", m.observation.same_route_behind}};
  j["normalisation"] = {{"max_route_nm", m.max_route_nm},
                        {"tas_min_mps", m.tas_min_mps},
                        {"tas_max_mps", m.tas_max_mps},
                        {"los_nm", m.los_nm}};
  j["training"] = {{"case", m.training_case},
                   {"density", m.training_density},
                   {"seed", m.training_seed},
                   {"episodes", m.episodes},
                   {"rolling_mean_score", m.rolling_mean_score},
                   {"rolling_window", m.rolling_window},
                   {"threads", m.threads},
                   {"source_revision", m.source_revision}};
  j["notes"] = m.notes;
  return j;
}

ModelInfo from_json(const nlohmann::json& j) {
  ModelInfo m;
  m.architecture = j.at("architecture").get<std::string>();
  m.dropout_p = j.at("dropout_p").get<double>();
  const auto& o = j.at("observation");
  m.observation.max_intruders = o.at("max_intruders").get<int>();
  m.observation.range_m = o.at("range_m").get<double>();
  m.observation.same_route_ahead = o.at("same_route_ahead").get<int>();
  m.observation.same_route_behind = o.at("same_route_behind").get<int>();
  const auto& n = j.at("normalisation");
  m.max_route_nm = n.at("max_route_nm").get<double>();
  m.tas_min_mps = n.at("tas_min_mps").get<double>();
  m.tas_max_mps = n.at("tas_max_mps").get<double>();
  m.los_nm = n.at("los_nm").get<double>();
  const auto& t = j.at("training");
  m.training_case = t.at("case").get<std::string>();
  m.training_density = t.at("density").get<std::string>();
  m.training_seed = t.at("seed").get<std::uint64_t>();
  m.episodes = t.at("episodes").get<long>();
  m.rolling_mean_score = t.at("rolling_mean_score").get<double>();
  m.rolling_window = t.at("rolling_window").get<int>();
  m.threads = t.at("threads").get<int>();
  m.source_revision = t.at("source_revision").get<std::string>();
  m.notes = j.value("notes", "");
  return m;
}

}  // namespace

void save_model(const std::string& path, const Model& model) {
  std::string out(kMagic, sizeof kMagic);
  put<std::uint32_t>(out, kModelFormatVersion);
  const std::string header = to_json(model.info).dump(2);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(header.size()));
  out += header;
  put<std::uint64_t>(out, kParameterCount);
  out.append(reinterpret_cast<const char*>(model.parameters.flat().data()), kParameterCount * sizeof(float));
  put<std::uint32_t>(out, crc32(out.data(), out.size()));
  write_file_atomically(path, out);
}

Model load_model(const std::string& path) {
  std::optional<MappedFile> file;
  try {
    file.emplace(path);
  } catch (const std::exception& e) {
    throw ModelError(std::string("model file: ") + e.what());
  }
  const std::string_view data = file->bytes();
  const auto fail = [&](const std::string& why) -> ModelError { return ModelError("model file " + path + ": " + why); };
  std::size_t pos = 0;
  const auto take = [&](void* dst, std::size_t n, const char* what) {
    if (data.size() < pos + n) {
      throw fail(std::string("truncated (") + std::to_string(data.size()) + " bytes; ends inside the " + what + ")");
    }
    std::memcpy(dst, data.data() + pos, n);
    pos += n;
  };
  char magic[8];
  take(magic, sizeof magic, "magic");
  if (std::memcmp(magic, kMagic, sizeof magic) != 0) throw fail("not a D2MAV-A model file (bad magic)");
  std::uint32_t version = 0, header_len = 0;
  take(&version, 4, "format version");
  if (version != kModelFormatVersion) {
    throw fail("format version " + std::to_string(version) + ", this build reads version " +
               std::to_string(kModelFormatVersion));
  }
  take(&header_len, 4, "header length");
  if (header_len > (1u << 20)) throw fail("corrupted (header length " + std::to_string(header_len) + ")");
  std::string header(header_len, '\0');
  take(header.data(), header_len, "header");
  std::uint64_t count = 0;
  take(&count, 8, "parameter count");
  if (count != kParameterCount) {
    throw fail("mismatched architecture: " + std::to_string(count) + " parameters, this network has " +
               std::to_string(kParameterCount));
  }
  Model model;
  take(model.parameters.flat().data(), kParameterCount * sizeof(float), "parameters");
  const std::uint32_t expected = crc32(data.data(), pos);
  std::uint32_t stored = 0;
  take(&stored, 4, "checksum");
  if (pos != data.size()) throw fail("corrupted (" + std::to_string(data.size() - pos) + " bytes after the checksum)");
  if (stored != expected) throw fail("corrupted (CRC-32 mismatch)");
  model.checksum = stored;
  try {
    model.info = from_json(nlohmann::json::parse(header));
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("corrupted header: ") + e.what());
  }
  if (model.info.architecture != architecture_name()) {
    throw fail("mismatched architecture '" + model.info.architecture + "', this build runs '" + architecture_name() + "'");
  }
  if (!model.parameters.flat().allFinite()) throw fail("corrupted (non-finite parameters)");
  return model;
}

namespace {
std::string hex8(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", v);
  return buf;
}
}  // namespace

std::string model_id(const std::string& path) {
  const MappedFile file(path);
  const std::string_view data = file.bytes();
  return hex8(data.size() >= 4 ? crc32(data.data(), data.size() - 4) : 0u);
}

std::string model_id(const Model& model) { return hex8(model.checksum); }

std::string default_model_path() { return data_path(DataItem::kModels) + "/d2mav_a_case_a.model"; }

}  // namespace atc::nn
