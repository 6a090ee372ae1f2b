#include "tools/experiment/report.h"

#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "airspace_sim/stats/paired_tests.h"
#include "airspace_sim/stats/summary_stats.h"
#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "doda/catalog/policy_catalog.h"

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
  const std::string dir = std::string(ATC_SOURCE_DIR) + "/tools/experiment/plots";
  bool ok = true;
  for (const auto& e : fs::directory_iterator(out_dir + "/plots")) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() != ".dat") continue;
    const bool bars = stem.rfind("scores_", 0) == 0;
    std::string vars = "data='" + e.path().string() + "'; out='" + (e.path().parent_path() / (stem + ".png")).string() +
                       "'; label='" + stem + "'";
    if (bars) {  // policies = (columns of the header - 1) / 2
      const std::string header = read_file(e.path().string()).substr(0, read_file(e.path().string()).find('\n'));
      vars += "; n=" + std::to_string(std::count(header.begin(), header.end(), ' ') / 2);
    }
    const std::string cmd = "gnuplot -e \"" + vars + "\" '" + dir + "/" + (bars ? "bars.gp" : "trajectory.gp") + "' 2>&1";
    ok = std::system(cmd.c_str()) == 0 && ok;
  }
  return ok;
}

}  // namespace atc
