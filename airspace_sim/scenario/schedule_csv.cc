#include "airspace_sim/scenario/schedule_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "airspace_sim/scenario/scenario_error.h"

namespace atc {
namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  s.erase(0, first);
  s.erase(s.find_last_not_of(" \t\r") + 1);
  return s;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::vector<ScheduledFlight> parse_schedule_csv(std::string_view text, const std::string& source) {
  std::vector<Diagnostic> problems;
  const auto problem = [&](int line, const std::string& column, const std::string& message) {
    problems.push_back({source, line, 0, column, message});
  };
  std::istringstream in{std::string(text)};
  std::string raw;
  int line = 0;
  std::optional<std::vector<std::string>> header;
  int t_col = -1, route_col = -1, callsign_col = -1, cas_col = -1;
  std::vector<ScheduledFlight> flights;
  while (std::getline(in, raw)) {
    ++line;
    const std::string text_line = trim(raw);
    if (text_line.empty() || text_line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv(text_line);
    if (!header) {
      header = cells;
      for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
        const std::string& c = cells[static_cast<std::size_t>(i)];
        int* col = c == "t_s" ? &t_col : c == "route" ? &route_col : c == "callsign" ? &callsign_col
                 : c == "cas_kts" ? &cas_col : nullptr;
        if (col == nullptr) {
          problem(line, "", "unknown column '" + c + "' (known: t_s, route, callsign, cas_kts)");
        } else if (*col >= 0) {
          problem(line, "", "column '" + c + "' given twice");
        } else {
          *col = i;
        }
      }
      if (t_col < 0 || route_col < 0) problem(line, "", "the header must name the columns t_s and route");
      if (!problems.empty()) throw ScenarioError(problems);
      continue;
    }
    if (cells.size() != header->size()) {
      problem(line, "", "expected " + std::to_string(header->size()) + " values, as the header names, got " +
                            std::to_string(cells.size()));
      continue;
    }
    ScheduledFlight f;
    f.file = source;
    f.line = line;
    const auto number = [&](int col, const char* name) -> std::optional<double> {
      const std::string& c = cells[static_cast<std::size_t>(col)];
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || !std::isfinite(v)) {
        problem(line, name, "expected a finite number, got '" + c + "'");
        return std::nullopt;
      }
      return v;
    };
    if (auto t = number(t_col, "t_s")) f.t_s = *t;
    f.route = cells[static_cast<std::size_t>(route_col)];
    if (f.route.empty()) problem(line, "route", "must not be empty");
    if (callsign_col >= 0) f.callsign = cells[static_cast<std::size_t>(callsign_col)];
    if (cas_col >= 0 && !cells[static_cast<std::size_t>(cas_col)].empty()) f.cas_kts = number(cas_col, "cas_kts");
    flights.push_back(std::move(f));
  }
  if (!header) problem(0, "", "the schedule file is empty: expected a header line t_s,route[,callsign][,cas_kts]");
  else if (flights.empty() && problems.empty()) problem(line, "", "the schedule lists no aircraft");
  if (!problems.empty()) throw ScenarioError(problems);
  return flights;
}

std::vector<ScheduledFlight> load_schedule_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({{path, 0, 0, "", "cannot open the schedule file"}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw ScenarioError({{path, 0, 0, "", "cannot read the schedule file"}});
  return parse_schedule_csv(buffer.str(), path);
}

}  // namespace atc
