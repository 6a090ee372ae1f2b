#include "tools/study/cell_scores.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "airspace_sim/util/atomic_file.h"

namespace atc::study {
namespace {

namespace fs = std::filesystem;

// simulations.csv: '#' comment lines, a header naming "seed" and "score".
void read_simulations(const fs::path& path, CellScores& c) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::string line;
  int seed_col = -1, score_col = -1, line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (seed_col < 0) {
      for (int i = 0; i < static_cast<int>(f.size()); ++i) {
        if (f[static_cast<std::size_t>(i)] == "seed") seed_col = i;
        if (f[static_cast<std::size_t>(i)] == "score") score_col = i;
      }
      if (seed_col < 0 || score_col < 0)
        throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": header lacks seed or score");
      continue;
    }
    const int need = std::max(seed_col, score_col);
    if (static_cast<int>(f.size()) <= need)
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": too few columns");
    try {
      c.seeds.push_back(std::stoull(f[static_cast<std::size_t>(seed_col)]));
      c.score.push_back(std::stod(f[static_cast<std::size_t>(score_col)]));
    } catch (const std::exception&) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": seed or score is not a number");
    }
  }
  if (c.seeds.empty()) throw std::runtime_error(path.string() + ": no simulations");
}

}  // namespace

std::vector<CellScores> read_experiment_cells(const std::string& experiment_dir) {
  const fs::path cells = fs::path(experiment_dir) / "cells";
  if (!fs::is_directory(cells)) throw std::runtime_error(cells.string() + ": no such directory (run the experiment first)");
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(cells)) {
    if (e.is_directory()) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());
  std::vector<CellScores> out;
  for (const fs::path& d : dirs) {
    if (!fs::exists(d / "summary.json")) continue;  // an unfinished cell
    CellScores c;
    try {
      const nlohmann::json j = nlohmann::json::parse(read_file((d / "summary.json").string()));
      c.scenario = j.at("scenario").at("name").get<std::string>();
      c.density = j.at("scenario").at("density").get<std::string>();
      c.policy = j.at("policy").at("name").get<std::string>();
      c.surveillance = j.at("surveillance").get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error((d / "summary.json").string() + ": " + e.what());
    }
    read_simulations(d / "simulations.csv", c);
    out.push_back(std::move(c));
  }
  if (out.empty()) throw std::runtime_error(cells.string() + ": no finished cell");
  return out;
}

std::string case_label(const std::string& scenario) {
  if (scenario.rfind("case_", 0) == 0 && scenario.size() == 6)
    return std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(scenario[5]))));
  return scenario;
}

}  // namespace atc::study
