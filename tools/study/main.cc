// atc_study: questions asked across several experiments.
//
//   atc_study pool --out results/doda_agents/verdict/sample seed1=DIR1 seed2=DIR2 ...
//       per-agent and pooled gains of every policy over the reference
//   atc_study sweep --param a --out DIR 0.01=DIR1 0.02=DIR2 ...
//       the gain of one policy as a function of a parameter, with a plot
//
// Each DIR is an experiment's output directory (its cells/ as atc_experiment
// wrote them); all must have flown the same cells on the same seeds.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <map>
#include <tuple>
#include <filesystem>
#include <iostream>

#include "airspace_sim/util/atomic_file.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/output_dir.h"
#include "tools/study/cell_scores.h"
#include "tools/study/pooling.h"

namespace {

using atc::fmt;
using atc::study::case_label;
using atc::study::LabelledCells;

// Both tests below 5%, the project's rule (results/README.md).
bool significant(const atc::PairedComparison& c) { return c.t_p_value < 0.05 && c.wilcoxon_p_value < 0.05; }

std::vector<LabelledCells> read_all(const std::vector<std::string>& args) {
  std::vector<LabelledCells> out;
  for (const std::string& a : args) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == a.size())
      throw std::invalid_argument("expected LABEL=EXPERIMENT_DIR, got '" + a + "'");
    out.push_back({a.substr(0, eq), atc::study::read_experiment_cells(a.substr(eq + 1))});
  }
  return out;
}

std::string gain_cell(const atc::PairedComparison& c) {
  return fmt("%+.2f ± %.2f%s", c.mean_difference, c.ci95_half_width, significant(c) ? " *" : "");
}

// The paper's order of the DODA variants; other policies after them, by name.
int policy_rank(const std::string& p) {
  const std::vector<std::string> order{"do", "da", "da+do"};
  const auto it = std::find(order.begin(), order.end(), p);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

void write_pool(std::vector<atc::study::PooledGain> gains, const std::string& out) {
  // Tables by density and surveillance, rows by case, then policy.
  std::stable_sort(gains.begin(), gains.end(), [](const auto& a, const auto& b) {
    return std::make_tuple(a.density, a.surveillance, a.scenario, policy_rank(a.policy), a.policy) <
           std::make_tuple(b.density, b.surveillance, b.scenario, policy_rank(b.policy), b.policy);
  });
  std::string csv = "case,density,surveillance,policy,reference,agent,n,mean_difference,ci95,t_p_value,wilcoxon_p_value,"
                    "significant_5pct\n";
  const auto row = [&](const atc::study::PooledGain& g, const std::string& who, const atc::PairedComparison& c) {
    csv += fmt("%s,%s,%s,%s,%s,%s,%d,%.4f,%.4f,%.3g,%.3g,%s\n", case_label(g.scenario).c_str(), g.density.c_str(),
               g.surveillance.c_str(), g.policy.c_str(), g.reference.c_str(), who.c_str(), c.n, c.mean_difference,
               c.ci95_half_width, c.t_p_value, c.wilcoxon_p_value, significant(c) ? "yes" : "no");
  };
  std::string md = "# DODA gains per agent and pooled\n\nScore difference (policy - " +
                   (gains.empty() ? std::string("reference") : gains.front().reference) +
                   ") with its 95% CI, paired by seed; * = paired t-test and Wilcoxon signed-rank test both p < "
                   "0.05. *Pooled over seeds*: the agents' gains averaged seed by seed, tested over the seeds (these "
                   "agents). *Pooled over agents*: the mean of the agents' mean gains, Student t on K - 1 degrees of "
                   "freedom (another agent of the same recipe).\n";
  std::string section;
  for (const auto& g : gains) {
    for (const auto& a : g.agents) row(g, a.agent, a.vs_reference);
    row(g, "pooled_over_seeds", g.over_seeds);
    row(g, "pooled_over_agents", g.over_agents);
    const std::string s = "\n## Density " + g.density + ", surveillance " + g.surveillance + "\n\n";
    if (s != section) {
      section = s;
      md += s + "| case | policy |";
      for (const auto& a : g.agents) md += " " + a.agent + " |";
      md += " pooled over seeds | t p | pooled over agents | t p |\n|---|---|";
      for (std::size_t i = 0; i < g.agents.size(); ++i) md += "---:|";
      md += "---:|---:|---:|---:|\n";
    }
    md += "| " + case_label(g.scenario) + " | " + g.policy + " |";
    for (const auto& a : g.agents) md += " " + gain_cell(a.vs_reference) + " |";
    md += " " + gain_cell(g.over_seeds) + fmt(" | %.2g | ", g.over_seeds.t_p_value) +
          fmt("%+.2f ± %.2f", g.over_agents.mean_difference, g.over_agents.ci95_half_width) +
          fmt(" | %.2g |\n", g.over_agents.t_p_value);
  }
  atc::write_file_atomically(out + "/pooled.csv", csv);
  atc::write_file_atomically(out + "/pooled.md", md);
  std::cout << md << "\nresults: " << out << "/pooled.md, pooled.csv\n";
}

void write_sweep(const std::string& param, const std::vector<LabelledCells>& points, const std::string& policy,
                 const std::string& reference, const std::string& out) {
  std::string csv = "param,value,case,density,surveillance,policy,reference,n,mean_difference,ci95,t_p_value,"
                    "wilcoxon_p_value,significant_5pct\n";
  std::string md = "# " + policy + " gain over " + reference + " as a function of " + param +
                   "\n\n95% CI, paired by seed; * = paired t and Wilcoxon both p < 0.05.\n\n| " + param + " |";
  std::vector<std::string> series;  // "B default"
  std::map<std::string, std::string> data;  // series -> gnuplot data lines
  std::string rows;
  double lo = 0.0, hi = 0.0;  // of the values: a span of 10x or more gets a log axis
  for (const LabelledCells& p : points) {
    char* end = nullptr;
    const double value = std::strtod(p.label.c_str(), &end);
    if (*end != '\0') throw std::invalid_argument("sweep value '" + p.label + "' is not a number");
    lo = (&p == &points.front()) ? value : std::min(lo, value);
    hi = (&p == &points.front()) ? value : std::max(hi, value);
    rows += "| " + p.label + " |";
    const auto gains = atc::study::pool_gains({p}, reference);
    for (const auto& g : gains) {
      if (g.policy != policy) continue;
      const atc::PairedComparison& c = g.agents.front().vs_reference;
      const std::string name = case_label(g.scenario) + " " + g.density;
      if (std::find(series.begin(), series.end(), name) == series.end()) series.push_back(name);
      csv += fmt("%s,%s,%s,%s,%s,%s,%s,%d,%.4f,%.4f,%.3g,%.3g,%s\n", param.c_str(), p.label.c_str(),
                 case_label(g.scenario).c_str(), g.density.c_str(), g.surveillance.c_str(), g.policy.c_str(),
                 reference.c_str(), c.n, c.mean_difference, c.ci95_half_width, c.t_p_value, c.wilcoxon_p_value,
                 significant(c) ? "yes" : "no");
      rows += " " + gain_cell(c) + " |";
      data[name] += fmt("%g %.4f %.4f\n", value, c.mean_difference, c.ci95_half_width);
    }
    rows += "\n";
  }
  if (series.empty()) throw std::invalid_argument("no cell of policy '" + policy + "' in the sweep's experiments");
  for (const auto& s : series) md += " " + s + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < series.size(); ++i) md += "---:|";
  md += "\n" + rows;
  const std::string stem = out + "/sweep_" + param;
  atc::write_file_atomically(stem + ".csv", csv);
  atc::write_file_atomically(stem + ".md", md);
  // The plot: one line with error bars per case and density.
  std::string gp = "set terminal pngcairo size 800,500\nset output '" + stem + ".png'\nset xlabel '" + param +
                   "'\nset ylabel 'score gain over " + reference + " (aircraft)'\nset title '" + policy +
                   " gain, 95% CI'\nset grid\nset key outside right\nset offsets graph 0.05, graph 0.05, 0, 0\n"
                   "set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2\n" +
                   std::string(lo > 0.0 && hi >= 10.0 * lo ? "set logscale x\n" : "") +
                   "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    gp += std::string(i ? ", " : "") + "'-' using 1:2:3 with yerrorlines title '" + series[i] + "'";
  }
  gp += "\n";
  for (const auto& s : series) gp += data[s] + "e\n";
  atc::write_file_atomically(stem + ".gp", gp);
  const bool plotted = std::system(("gnuplot '" + stem + ".gp' 2>/dev/null").c_str()) == 0;
  std::cout << md << "\nresults: " << stem << ".md, .csv" << (plotted ? ", .png" : " (gnuplot missing: no picture)")
            << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"atc_study: per-agent and pooled gains across experiments (pool), or a gain as a function of a\n"
               "parameter (sweep). Each argument is LABEL=EXPERIMENT_DIR."};
  app.require_subcommand(1);
  std::string out, reference = "baseline", policy = "da+do", param;
  std::vector<std::string> dirs;
  CLI::App* pool = app.add_subcommand("pool", "Per-agent and pooled gains of every policy over the reference");
  CLI::App* sweep = app.add_subcommand("sweep", "The gain of one policy as a function of a parameter");
  for (CLI::App* sub : {pool, sweep}) {
    sub->add_option("--out", out, "Output directory")->required();
    sub->add_option("--reference", reference, "Reference policy (default baseline)");
    sub->add_option("experiments", dirs, "LABEL=EXPERIMENT_DIR ...")->required();
  }
  sweep->add_option("--param", param, "Name of the swept parameter (labels are its values)")->required();
  sweep->add_option("--policy", policy, "Policy whose gain is plotted (default da+do)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<LabelledCells> experiments = read_all(dirs);
    atc::prepare_output_dir(out, "--out");
    if (*pool) {
      write_pool(atc::study::pool_gains(experiments, reference), out);
    } else {
      write_sweep(param, experiments, policy, reference, out);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "atc_study: " << e.what() << "\n";
    return 2;
  }
}
