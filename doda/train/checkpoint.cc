#include "doda/train/checkpoint.h"

#include <zlib.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "airspace_sim/util/atomic_file.h"
#include "doda/nn/binary_io.h"

namespace atc::train {
namespace {

using nn::crc32;
using nn::put;

constexpr char kMagic[8] = {'A', 'T', 'C', 'C', 'K', 'P', 'T', '1'};

void put_floats(std::string& out, const nn::Vector<float>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), static_cast<std::size_t>(v.size()) * sizeof(float));
}

// Reads from a checked buffer; every shortfall names the file.
class Reader {
 public:
  Reader(const std::string& path, const std::string& data) : path_(path), data_(data) {}
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(std::size_t n, const char* what) {
    need(n, what);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void floats(nn::Vector<float>& v, const char* what) {
    const std::size_t n = static_cast<std::size_t>(v.size()) * sizeof(float);
    need(n, what);
    std::memcpy(v.data(), data_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n, const char* what) const {
    if (data_.size() - pos_ < n) throw std::runtime_error(path_ + ": truncated checkpoint (in " + what + ")");
  }
  const std::string& path_;
  const std::string& data_;
  std::size_t pos_ = 0;
};

}  // namespace

void save_checkpoint(const std::string& path, const TrainCheckpoint& c) {
  nlohmann::ordered_json h;
  h["episode"] = c.episode;
  h["update"] = c.update;
  h["window"] = c.window;
  h["window_sum"] = c.window_sum;
  h["best_rolling_mean"] = c.best_rolling_mean;
  h["best_at_episode"] = c.best_at_episode;
  h["adam_steps"] = c.adam.t;
  h["config"] = c.config_json;
  const std::string header = h.dump();
  std::string out(kMagic, sizeof kMagic);
  put<std::uint64_t>(out, header.size());
  out += header;
  put<std::uint64_t>(out, static_cast<std::uint64_t>(nn::kParameterCount));
  put_floats(out, c.parameters.flat());
  put_floats(out, c.adam.m);
  put_floats(out, c.adam.v);
  put<std::uint64_t>(out, c.curve_csv.size());
  out += c.curve_csv;
  put<std::uint32_t>(out, crc32(out.data(), out.size()));
  write_file_atomically(path, out);
}

TrainCheckpoint load_checkpoint(const std::string& path) {
  const std::string data = read_file(path);
  if (data.size() < sizeof kMagic + 4 || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error(path + ": not a training checkpoint (bad magic)");
  std::uint32_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - 4, 4);
  if (stored != crc32(data.data(), data.size() - 4))
    throw std::runtime_error(path + ": checkpoint checksum mismatch (corrupted or truncated)");
  const std::string body = data.substr(0, data.size() - 4);
  Reader r(path, body);
  r.bytes(sizeof kMagic, "magic");
  const auto header_len = r.get<std::uint64_t>("header length");
  const std::string header = r.bytes(header_len, "header");
  TrainCheckpoint c;
  try {
    const nlohmann::json h = nlohmann::json::parse(header);
    c.episode = h.at("episode").get<long>();
    c.update = h.at("update").get<long>();
    c.window = h.at("window").get<std::vector<double>>();
    c.window_sum = h.at("window_sum").get<double>();
    c.best_rolling_mean = h.at("best_rolling_mean").get<double>();
    c.best_at_episode = h.at("best_at_episode").get<long>();
    c.adam.t = h.at("adam_steps").get<long>();
    c.config_json = h.at("config").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": bad checkpoint header: " + e.what());
  }
  const auto count = r.get<std::uint64_t>("parameter count");
  if (count != static_cast<std::uint64_t>(nn::kParameterCount))
    throw std::runtime_error(path + ": checkpoint holds " + std::to_string(count) + " parameters, this network has " +
                             std::to_string(nn::kParameterCount));
  const auto n = static_cast<Eigen::Index>(count);
  c.adam.m.resize(n);
  c.adam.v.resize(n);
  r.floats(c.parameters.flat(), "parameters");
  r.floats(c.adam.m, "Adam m");
  r.floats(c.adam.v, "Adam v");
  const auto curve_len = r.get<std::uint64_t>("curve length");
  c.curve_csv = r.bytes(curve_len, "learning curve");
  if (r.pos() != body.size()) throw std::runtime_error(path + ": trailing bytes after the checkpoint");
  return c;
}

}  // namespace atc::train
