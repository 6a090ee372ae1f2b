#include "tools/experiment/report.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "airspace_sim/stats/paired_tests.h"
#include "airspace_sim/stats/summary_stats.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "doda/catalog/policy_catalog.h"
#include "idl/wire/qos_profile.h"
#include "airspace_sim/util/data_dir.h"

namespace atc {
namespace {

namespace fs = std::filesystem;


std::string case_label(const Cell& c) {
  std::string s = fs::path(c.scenario).stem().string();
  if (s.rfind("case_", 0) == 0) s = s.substr(5);
  if (s.size() == 1) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

/// Cells grouped by (density, profile), each a case x policy table.
struct Group {
  std::string density, profile;
  std::vector<std::string> cases, policies;
  std::map<std::pair<std::string, std::string>, const CellRecord*> cells;  // (case, policy)
};

std::vector<Group> groups_of(const ExperimentSpec& spec, const std::vector<CellRecord>& cells) {
  std::vector<Group> out;
  for (const std::string& d : spec.densities) {
    for (const std::string& p : spec.profiles) {
      Group g{d, fs::path(p).stem().string(), {}, spec.policies, {}};
      for (const std::string& c : spec.cases) {
        for (const CellRecord& r : cells) {
          if (r.cell.scenario == c && r.cell.density == d && r.cell.profile == p) {
            if (std::find(g.cases.begin(), g.cases.end(), case_label(r.cell)) == g.cases.end()) {
              g.cases.push_back(case_label(r.cell));
            }
            g.cells[{case_label(r.cell), r.cell.policy}] = &r;
          }
        }
      }
      out.push_back(std::move(g));
    }
  }
  return out;
}

std::string markdown_table(const Group& g, const std::function<std::string(const CellRecord&)>& cell) {
  std::string t = "| case |";
  for (const std::string& p : g.policies) t += " " + p + " |";
  t += "\n|---|";
  for (std::size_t i = 0; i < g.policies.size(); ++i) t += "---:|";
  t += "\n";
  for (const std::string& c : g.cases) {
    t += "| " + c + " |";
    for (const std::string& p : g.policies) {
      const auto it = g.cells.find({c, p});
      t += " " + (it != g.cells.end() ? cell(*it->second) : std::string("-")) + " |";
    }
    t += "\n";
  }
  return t;
}

// --- Chart titles in words, from what the cells flew ------------------------

/// "Case B", "Case B-D" (consecutive one-letter cases), "Case A, C".
std::string case_words(const std::vector<std::string>& labels) {
  bool run = labels.size() > 2;
  for (std::size_t i = 0; run && i < labels.size(); ++i) {
    run = labels[i].size() == 1 && (i == 0 || labels[i][0] == labels[i - 1][0] + 1);
  }
  if (run) return "Case " + labels.front() + "-" + labels.back();
  std::string s;
  for (const std::string& l : labels) s += (s.empty() ? "" : ", ") + l;
  return "Case " + s;
}

/// "perfect surveillance", or the profile's name and what it does to the reports.
std::string surveillance_words(const std::string& profile) {
  const std::string name = fs::path(profile).stem().string();
  try {
    const SurveillanceModel m = wire::surveillance_from_profile(profile_path(profile));
    if (m.is_perfect()) return "perfect surveillance";
    std::string parts;
    const auto add = [&parts](const std::string& p) { parts += (parts.empty() ? "" : ", ") + p; };
    if (m.position_sigma_m > 0) add(fmt("position error %g m", m.position_sigma_m));
    if (m.speed_sigma_mps > 0) add(fmt("speed error %g m/s", m.speed_sigma_mps));
    if (m.loss_probability > 0) add(fmt("%g%% of reports lost", 100.0 * m.loss_probability));
    if (m.delay_updates > 0) add(fmt("reports %d update%s late", m.delay_updates, m.delay_updates == 1 ? "" : "s"));
    return name + " surveillance (" + parts + ")";
  } catch (const std::exception&) {
    return "surveillance profile " + name;
  }
}

std::string policy_words(const std::string& p) {
  if (p == "baseline") return "the plain agent (baseline)";
  if (p == "da" || p == "do" || p == "da+do" || p == "mvp") {
    std::string u = p;
    for (char& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return u;
  }
  return p;
}

/// The finished cells of an output directory by name, with their first seed,
/// read back from their cell.json (what the charts were drawn from).
std::map<std::string, std::pair<Cell, std::uint64_t>> cells_on_disk(const std::string& out_dir) {
  std::map<std::string, std::pair<Cell, std::uint64_t>> out;
  if (!fs::is_directory(out_dir + "/cells")) return out;
  for (const auto& e : fs::directory_iterator(out_dir + "/cells")) {
    const fs::path p = e.path() / "cell.json";
    if (!fs::is_regular_file(p)) continue;
    const nlohmann::json j = nlohmann::json::parse(read_file(p.string()), nullptr, false);
    if (j.is_discarded() || !j.contains("fingerprint")) continue;
    const nlohmann::json f = nlohmann::json::parse(j.value("fingerprint", ""), nullptr, false);
    if (f.is_discarded() || !f.contains("cell") || f["cell"].size() != 4) continue;
    const Cell c{f["cell"][0].get<std::string>(), f["cell"][1].get<std::string>(), f["cell"][2].get<std::string>(),
                 f["cell"][3].get<std::string>()};
    out[c.name()] = {c, f.value("seed", std::uint64_t{1})};
  }
  return out;
}

/// Characters that would end the quoting of `gnuplot -e "...='...'"`.
std::string quotable(std::string s) {
  std::erase_if(s, [](char ch) { return ch == '\'' || ch == '"' || ch == '`' || ch == '$' || ch == '\\'; });
  return s;
}

}  // namespace

void write_report(const ExperimentSpec& spec, const std::vector<CellRecord>& cells, const std::string& out_dir) {
  std::string csv = "case,density,profile,policy,simulations,score_mean,score_ci95,score_sd,los_mean,los_ci95,"
                    "speed_changes_mean,flight_time_min_mean\n";
  for (const CellRecord& r : cells) {
    const MeanCi s = mean_ci95(r.score), l = mean_ci95(r.los_events), sc = mean_ci95(r.speed_changes),
                 ft = mean_ci95(r.flight_time_s);
    csv += fmt("%s,%s,%s,%s,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.3f\n", case_label(r.cell).c_str(), r.cell.density.c_str(),
               fs::path(r.cell.profile).stem().string().c_str(), r.cell.policy.c_str(), s.n, s.mean, s.half_width, s.sd,
               l.mean, l.half_width, sc.mean, ft.mean / 60.0);
  }
  write_file_atomically(out_dir + "/table.csv", csv);

  std::string md = "# " + spec.name + "\n\n" + spec.description + "\n\n" +
                   fmt("%d simulations per cell, simulation i of every cell flies seed %llu + i (%s).\n",
                       spec.simulations, static_cast<unsigned long long>(spec.seed),
                       spec.runtime == Runtime::kDistributed ? "distributed runtime, lockstep" : "in process");
  std::string cmp_csv = "case,density,profile,policy,reference,n,mean_difference,ci95,t_p_value,wilcoxon_p_value,"
                        "significant_5pct\n";
  std::string cmp_md;
  fs::create_directories(out_dir + "/plots");
  for (const Group& g : groups_of(spec, cells)) {
    md += "\n## Score out of 30 (mean ± 95% CI), density " + g.density + ", surveillance " + g.profile + "\n\n";
    md += markdown_table(g, [](const CellRecord& r) {
      const MeanCi m = mean_ci95(r.score);
      return fmt("%.2f ± %.2f", m.mean, m.half_width);
    });
    md += "\n### LoS events per simulation (mean ± 95% CI)\n\n";
    md += markdown_table(g, [](const CellRecord& r) {
      const MeanCi m = mean_ci95(r.los_events);
      return fmt("%.2f ± %.2f", m.mean, m.half_width);
    });
    md += "\n### Speed changes per simulation, mean flight time (min)\n\n";
    md += markdown_table(g, [](const CellRecord& r) {
      return fmt("%.0f, %.1f", mean_ci95(r.speed_changes).mean, mean_ci95(r.flight_time_s).mean / 60.0);
    });

    // Paired comparisons against the reference policy (same seeds, same traffic).
    std::string rows;
    for (const std::string& c : g.cases) {
      const auto ref = g.cells.find({c, spec.reference});
      if (ref == g.cells.end()) continue;
      for (const std::string& p : g.policies) {
        if (p == spec.reference || !is_learned(p)) continue;
        const auto it = g.cells.find({c, p});
        if (it == g.cells.end()) continue;
        const PairedComparison pc = compare_paired(it->second->score, ref->second->score);
        const bool sig = pc.wilcoxon_p_value < 0.05 && pc.t_p_value < 0.05;
        cmp_csv += fmt("%s,%s,%s,%s,%s,%d,%.4f,%.4f,%.3g,%.3g,%s\n", c.c_str(), g.density.c_str(), g.profile.c_str(),
                       p.c_str(), spec.reference.c_str(), pc.n, pc.mean_difference, pc.ci95_half_width, pc.t_p_value,
                       pc.wilcoxon_p_value, sig ? "yes" : "no");
        rows += fmt("| %s | %s | %+.2f ± %.2f | %.2g | %.2g | %s |\n", c.c_str(), p.c_str(), pc.mean_difference,
                    pc.ci95_half_width, pc.t_p_value, pc.wilcoxon_p_value, sig ? "**yes**" : "no");
      }
    }
    if (!rows.empty()) {
      cmp_md += "\n## Against " + spec.reference + ", density " + g.density + ", surveillance " + g.profile + "\n\n" +
                "| case | policy | score difference (95% CI) | paired t p | Wilcoxon p | significant (both < 0.05) |\n"
                "|---|---|---:|---:|---:|---|\n" + rows;
    }

    // Bar chart data: one row per case, mean and CI per policy.
    std::string dat = "case";
    for (const std::string& p : g.policies) dat += " " + p + " " + p + "_ci";
    dat += "\n";
    for (const std::string& c : g.cases) {
      dat += c;
      for (const std::string& p : g.policies) {
        const auto it = g.cells.find({c, p});
        const MeanCi m = it != g.cells.end() ? mean_ci95(it->second->score) : MeanCi{};
        dat += fmt(" %.4f %.4f", m.mean, m.half_width);
      }
      dat += "\n";
    }
    write_file_atomically(out_dir + "/plots/scores_" + g.density + "_" + g.profile + ".dat", dat);
  }
  write_file_atomically(out_dir + "/table.md", md);
  write_file_atomically(out_dir + "/comparisons.csv", cmp_csv);
  write_file_atomically(out_dir + "/comparisons.md",
                        "# " + spec.name + ": DODA against " + spec.reference +
                            " on common seeds\n\nPositive differences favour the DODA variant. Significant: both the "
                            "paired t-test and the Wilcoxon signed-rank test give p < 0.05.\n" +
                            cmp_md);
}

bool render_plots(const std::string& out_dir) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) return false;
  const std::string dir = data_path(DataItem::kPlots);
  const auto cells = cells_on_disk(out_dir);
  bool ok = true;
  for (const auto& e : fs::directory_iterator(out_dir + "/plots")) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ".dat") continue;
    const bool bars = stem.rfind("scores_", 0) == 0;
    std::string title = stem, vars;
    if (bars) {
      // Header: case, then a mean and a CI column per policy; one row per case.
      std::istringstream text(read_file(e.path().string()));
      std::string line, word, policies;
      std::getline(text, line);
      std::istringstream header(line);
      header >> word;
      for (int i = 0; header >> word; ++i) {
        if (i % 2 == 0) policies += (policies.empty() ? "" : " ") + word;
      }
      std::vector<std::string> cases;
      while (std::getline(text, line)) {
        if (std::istringstream(line) >> word) cases.push_back(word);
      }
      for (const auto& [name, cell] : cells) {  // the group's density and profile, as the cells flew them
        const Cell& c = cell.first;
        if ("scores_" + c.density + "_" + fs::path(c.profile).stem().string() == stem) {
          title = case_words(cases) + ", " + c.density + " density, " + surveillance_words(c.profile);
          break;
        }
      }
      vars = "; policies='" + quotable(policies) + "'";
    } else if (const auto it = cells.find(stem.rfind("trajectory_", 0) == 0 ? stem.substr(11) : std::string());
               it != cells.end()) {
      const Cell& c = it->second.first;
      title = case_words({case_label(c)}) + ", " + c.density + " density, " + surveillance_words(c.profile);
      vars = "; detail='" +
             quotable(fmt("simulation 0 (seed %llu), flown by ", static_cast<unsigned long long>(it->second.second)) +
                      policy_words(c.policy)) +
             "'";
    }
    vars = "data='" + e.path().string() + "'; out='" + (e.path().parent_path() / (stem + ".png")).string() +
           "'; label='" + quotable(title) + "'" + vars;
    const std::string cmd = "gnuplot -e \"" + vars + "\" '" + dir + "/" + (bars ? "bars.gp" : "trajectory.gp") + "' 2>&1";
    ok = std::system(cmd.c_str()) == 0 && ok;
  }
  return ok;
}

}  // namespace atc
