// The report's README.md (declared in report.hpp).

#include <cmath>
#include <cstdio>
#include <sstream>

#include "compare/report.hpp"
#include "compare/run.hpp"
#include "core/json_io.hpp"
#include "core/statistics.hpp"
#include "soccer/test_battery.hpp"

namespace gnp::compare {

using nlohmann::json;

namespace {

// The README's significance level and the metrics its significance tables show.
constexpr double alpha = 0.05;
const char* const significance_metrics[] = {"fitness", "balls_per_minute", "close_to_wall_steps",
                                            "wall_contacts"};

// Three significant digits for the mean, the half-width to the same decimal place.
std::string cell(const confidence_interval& ci, bool integer = false) {
  if (std::isnan(ci.mean)) return "-";
  char buf[96];
  if (integer) {
    if (std::isnan(ci.half_width) || ci.half_width == 0.0)
      std::snprintf(buf, sizeof buf, "%.0f", ci.mean);
    else
      std::snprintf(buf, sizeof buf, "%.0f ± %.0f", ci.mean, ci.half_width);
    return buf;
  }
  const double mag = std::abs(ci.mean) > 0 ? std::floor(std::log10(std::abs(ci.mean))) : 0.0;
  const int decimals = static_cast<int>(std::max(0.0, std::min(6.0, 2.0 - mag)));
  if (std::isnan(ci.half_width))
    std::snprintf(buf, sizeof buf, "%.*f", decimals, ci.mean);
  else
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, ci.mean, decimals, ci.half_width);
  return buf;
}

std::string p_text(double p) {
  if (std::isnan(p)) return "-";
  char buf[32];
  if (p < 0.001)
    std::snprintf(buf, sizeof buf, "%.1e", p);
  else
    std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

std::string fixed_text(double x, int digits) {
  if (std::isnan(x)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%+.*f", digits, x);
  return buf;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    if (ch == '|') out += "\\";
    out += ch;
  }
  return out;
}

std::string fitness_id(const json& problem) {
  const json& f = problem.at("params").at("fitness");
  if (f.is_string()) return f.get<std::string>();
  return f.is_object() && f.contains("id") && f.at("id").is_string() ? f.at("id").get<std::string>()
                                                                     : f.dump();
}

void scenario_columns(std::ostringstream& os, const std::vector<std::string>& scopes) {
  os << "| method |";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << " `" << scopes[s] << "` |";
  os << "\n|---|";
  for (std::size_t s = 1; s < scopes.size(); ++s)
    os << "---|";
  os << '\n';
}

void significance_section(std::ostringstream& os, const compare_config& c,
                          const significance& sig) {
  if (sig.family.empty()) return;
  const auto& metrics = compare_metrics();
  os << "## Which differences are significant\n\n"
        "All test scenarios together. Each comparison: the difference of the means over the "
        "seeds (first method minus second), the two-sided p-values of Welch's t-test and of the "
        "Mann-Whitney U test, each Holm-corrected over the "
     << sig.family.size() << " comparisons of the family (the reference `" << c.reference
     << "` against every other method, and the listed pairs), and Cliff's delta (positive: the "
        "first method tends to be larger). **Bold**: significant at "
     << alpha
     << " after the correction in both tests. Every scope and metric, with the raw p-values, is "
        "in `comparisons.csv` and `summary.json`.\n\n";
  std::vector<std::string> significant, one_test, not_significant;
  for (const char* name : significance_metrics) {
    std::size_t k = sig.metrics.size();
    for (std::size_t i = 0; i < sig.metrics.size(); ++i)
      if (std::string(metrics[sig.metrics[i]].name) == name) k = i;
    if (k == sig.metrics.size()) continue;
    const compare_metric& m = metrics[sig.metrics[k]];
    os << "### " << m.label << (m.unit[0] ? std::string(" (") + m.unit + ")" : "") << "\n\n"
       << "| comparison | difference | Welch p (Holm) | Mann-Whitney p (Holm) | Cliff's delta "
          "|\n|---|---|---|---|---|\n";
    for (std::size_t f = 0; f < sig.family.size(); ++f) {
      const comparison_cell& x = sig.cells.at(0).at(k).at(f);
      const bool both = x.welch_holm < alpha && x.u_holm < alpha;
      const bool either = x.welch_holm < alpha || x.u_holm < alpha;
      const std::string pair = md_escape(c.methods[sig.family[f].a].label) + " vs " +
                               md_escape(c.methods[sig.family[f].b].label);
      os << "| " << (both ? "**" + pair + "**" : pair) << " | "
         << fixed_text(x.mean_a - x.mean_b, 3) << " | " << p_text(x.welch.p) << " ("
         << p_text(x.welch_holm) << ") | " << p_text(x.u.p) << " (" << p_text(x.u_holm) << ") | "
         << fixed_text(x.cliffs_delta, 2) << " |\n";
      const std::string what = "`" + c.methods[sig.family[f].a].name + "` vs `" +
                               c.methods[sig.family[f].b].name + "` (" + m.name + ")";
      (both ? significant : either ? one_test : not_significant).push_back(what);
    }
    os << '\n';
  }
  auto list = [&](const char* title, const std::vector<std::string>& items) {
    os << "- " << title << " (" << items.size() << "): ";
    for (std::size_t i = 0; i < items.size(); ++i)
      os << (i ? ", " : "") << items[i];
    os << (items.empty() ? "none" : "") << "\n";
  };
  os << "In the tables above, after Holm's correction at " << alpha << ":\n\n";
  list("significant in both tests", significant);
  list("significant in one test only", one_test);
  list("not significant", not_significant);
  os << '\n';
}

}  // namespace

std::string readme(const compare_config& c, const compare_options& o,
                   const soccer::test_battery& battery, const suite_results& results,
                   const significance& sig) {
  std::ostringstream os;
  const auto scopes = scope_names(c);
  const auto& metrics = compare_metrics();
  std::string seeds;
  for (const auto s : c.seeds)
    seeds += (seeds.empty() ? "" : ", ") + std::to_string(s);
  const auto& episode = battery.scoring().episode();
  os << "# Method comparison\n\n";
  if (!c.description.empty()) os << c.description << "\n\n";
  os << "Made by `" << o.command << "`: seeds " << seeds
     << (c.quick_applied ? ", **quick profile** (shrunk budgets: a smoke test, not a result)" : "")
     << ".\n\n";
  os << "Every method is tested on the test battery of its seed (the same starts and respawns "
        "for every method, whatever its training): ";
  for (std::size_t s = 0; s < battery.size(); ++s)
    os << (s ? ", " : "") << "`" << battery.scenario_id(s) << "` (" << battery.episodes(s)
       << " episodes)";
  os << ", episodes of " << episode.steps << " steps ("
     << format_double(static_cast<double>(episode.steps) / 60.0)
     << " s), scored by the fitness function `" << fitness_id(c.scoring_problem)
     << "` (parameters in `summary.json`) of the `problem` of "
     << (c.scoring_source == "inline" ? std::string("the compare config")
                                      : "`" + c.scoring_source + "`")
     << " (the \"combined fitness\" column). Evolved methods are tested with the fittest "
        "individual of their newest checkpoint, learning off and greedy sub-node choice; "
        "trained methods with their greedy model.\n\n";
  os << "Each cell: mean ± half-width of the 95% confidence interval over the seeds (Student t, "
        "n - 1 degrees of freedom); per-seed values in `summary.json`.\n\n";

  auto table = [&](std::size_t scope, const std::vector<std::size_t>& cols) {
    os << "| method |";
    for (const auto k : cols)
      os << ' ' << md_escape(metrics[k].label)
         << (metrics[k].unit[0] ? std::string(" (") + metrics[k].unit + ")" : "") << " |";
    os << "\n|---|";
    for (std::size_t k = 0; k < cols.size(); ++k)
      os << "---|";
    os << '\n';
    for (std::size_t i = 0; i < c.methods.size(); ++i) {
      os << "| " << md_escape(c.methods[i].label) << " |";
      for (const auto k : cols)
        os << ' ' << cell(seed_interval(results[i], scope, k), k >= 7) << " |";
      os << '\n';
    }
    os << '\n';
  };
  os << "## All test scenarios together\n\n";
  table(0, {0, 1, 2, 3, 4, 5, 6});
  significance_section(os, c, sig);
  os << "## Combined fitness per scenario\n\n";
  scenario_columns(os, scopes);
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    os << "| " << md_escape(c.methods[i].label) << " |";
    for (std::size_t s = 1; s < scopes.size(); ++s)
      os << ' ' << cell(seed_interval(results[i], s, 6)) << " |";
    os << '\n';
  }
  os << "\n## Wall contacts / close-to-wall steps per episode, per scenario\n\n";
  scenario_columns(os, scopes);
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    os << "| " << md_escape(c.methods[i].label) << " |";
    for (std::size_t s = 1; s < scopes.size(); ++s)
      os << ' ' << cell(seed_interval(results[i], s, 3)) << " / "
         << cell(seed_interval(results[i], s, 4)) << " |";
    os << '\n';
  }
  os << "\n## Training cost\n\n"
        "Evaluations: individuals evaluated by evolution (hill-climbing included). Simulated "
        "steps: control steps spent making the controller (training steps, or evaluations x "
        "episodes x steps plus the steps that trained the evolved graph's node models, trained "
        "per seed). Seconds: wall time on the machine that made the report, the only "
        "non-deterministic column (`timing.csv`; a method-seed that found its node models "
        "already trained by another method of the same seed did not pay for them).\n\n"
        "| method | evaluations | simulated steps | seconds |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    std::vector<double> secs;
    for (const auto& r : results[i])
      secs.push_back(r.seconds);
    os << "| " << md_escape(c.methods[i].label) << " | "
       << cell(seed_interval(results[i], 0, 7), true) << " | "
       << cell(seed_interval(results[i], 0, 8), true) << " | "
       << cell(mean_confidence_interval(secs)) << " |\n";
  }
  os << "\n## Features\n\n"
        "| method | kind | multi-behaviour | what must be calibrated | online learning | "
        "integration of trained nodes | extra learning stage |\n|---|---|---|---|---|---|---|\n";
  for (const auto& m : c.methods) {
    os << "| " << md_escape(m.label) << " | " << kind_name(m.kind);
    for (const auto& k : feature_keys())
      os << " | " << md_escape(m.features.value(k, ""));
    os << " |\n";
  }
  os << "\n## Figures\n\n"
        "Drawn from this folder by `python3 tools/plot_report.py "
     << o.out.string()
     << "` (PNG and SVG in `figures/`):\n\n"
        "- `figures/learning_angle_50.png`, `figures/learning_angle_500.png`: mean |angle to "
        "ball| per 50 and per 500 training steps, mean and 95% band over the seeds (trained "
        "methods)\n"
        "- `figures/learning_close_wall_500.png`: close-to-wall steps per 500 training steps\n"
        "- `figures/evolution_best.png`: best fitness per generation, mean and band (evolved "
        "methods)\n"
        "- `figures/hill_climbing_top3.png`: mean fitness of the three fittest per generation, "
        "with and without hill-climbing\n"
        "- `figures/traces.png`: robot and ball paths on the field, first seed, first episode "
        "of each traced scenario\n"
        "- `figures/graph-<method>.png`: the best GNP graph of the first seed (Graphviz)\n\n";
  if (!c.traces.empty() && !c.seeds.empty()) {
    os << "## Replays\n\n"
          "The first episode of each traced scenario, first seed, as a `gnp replay` page (one "
          "self-contained HTML file: field, robot, ball, timeline, metrics and, for GNP rows, the "
          "graph with its executing node); written by the run into `methods/` beside the CSV "
          "traces.\n\n| method |";
    for (const std::string& t : c.traces)
      os << ' ' << t << " |";
    os << "\n|---|";
    for (std::size_t i = 0; i < c.traces.size(); ++i)
      os << "---|";
    os << '\n';
    const std::string seed_dir = "seed-" + std::to_string(c.seeds.front());
    for (const compare_method& m : c.methods) {
      os << "| " << md_escape(m.name) << " |";
      for (const std::string& t : c.traces)
        os << " [replay](methods/" << m.name << '/' << seed_dir << "/traces/" << t << ".html) |";
      os << '\n';
    }
    os << '\n';
  }
  os << "## Files\n\n"
        "- `summary.csv`, `summary.json`: the tables above with every scope, the per-seed "
        "values and the comparisons with the reference (deterministic: the same config and "
        "seeds give the same bytes)\n"
        "- `comparisons.csv`: every comparison of the family, per scope and metric\n"
        "- `timing.csv`: seconds per method\n"
        "- `methods/<method>/seed-<s>/`: `test.json`, `inputs.json`, `timing.json`, `run/` "
        "(evolved: the run directory), `model.json` and `curve.csv` (trained), `traces/` (first "
        "seed: `<scenario>.csv` and its replay page `<scenario>.html`)\n";
  return os.str();
}

}  // namespace gnp::compare
