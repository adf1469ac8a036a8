#include "compare/report.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "compare/run.hpp"
#include "core/individual.hpp"
#include "core/json_io.hpp"
#include "core/statistics.hpp"

namespace gnp::compare {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr const char* summary_format = "gnp.compare-summary";

double number_at(const json& obj, const char* key) {
  if (!obj.is_object() || !obj.contains(key) || !obj.at(key).is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return obj.at(key).get<double>();
}

json number(double x) {
  return detail::number_or_null(x);
}

const char* method_text(u_method m) {
  return m == u_method::exact ? "exact" : "asymptotic";
}

}  // namespace

const std::vector<compare_metric>& compare_metrics() {
  static const std::vector<compare_metric> m = {
      {"balls_per_minute", "balls reached per minute", "1/min", true},
      {"mean_abs_ball_angle_deg", "mean |angle to ball|", "deg", true},
      {"mean_time_to_reach_s", "mean time to reach", "s", true},
      {"wall_contacts", "wall contacts per episode", "", true},
      {"close_to_wall_steps", "close-to-wall steps per episode", "steps", true},
      {"mean_speed_mps", "mean speed", "m/s", true},
      {"fitness", "combined fitness", "", true},
      {"evaluations", "training cost: evaluations", "", false},
      {"simulated_steps", "training cost: simulated steps", "steps", false},
  };
  return m;
}

confidence_interval seed_interval(const std::vector<seed_result>& seeds, std::size_t scope,
                                  std::size_t metric) {
  std::vector<double> v;
  for (const auto& r : seeds)
    v.push_back(r.scopes.at(scope).second.at(metric));
  return mean_confidence_interval(v);
}

std::vector<double> scope_values(const json& scope, const json& cost) {
  const json& m = scope.at("metrics");
  const double time = number_at(m, "time_s");
  const double balls = number_at(m, "balls_reached");
  return {time > 0 ? balls / time * 60.0 : std::numeric_limits<double>::quiet_NaN(),
          number_at(m, "mean_abs_ball_angle_deg"),
          number_at(m, "mean_time_to_reach_s"),
          number_at(m, "wall_contacts"),
          number_at(m, "close_to_wall_steps"),
          number_at(m, "mean_speed_mps"),
          number_at(scope, "fitness"),
          number_at(cost, "evaluations"),
          number_at(cost, "simulated_steps")};
}

std::vector<std::string> scope_names(const compare_config& c) {
  std::vector<std::string> out{"all"};
  for (const auto& s : c.scenarios)
    out.push_back(s.at("id").get<std::string>());
  return out;
}

seed_result read_result(const compare_config& c, const method_seed& ms) {
  const json t = read_json_file(ms.dir / "test.json");
  seed_result r;
  r.seed = ms.seed;
  r.scopes.emplace_back("all", scope_values(t.at("all"), t.at("cost")));
  const auto names = scope_names(c);
  for (std::size_t s = 1; s < names.size(); ++s) {
    const json* found = nullptr;
    for (const auto& sc : t.at("scenarios"))
      if (sc.at("scenario") == names[s]) found = &sc;
    if (found == nullptr)
      throw std::runtime_error((ms.dir / "test.json").string() + ": no scenario " + names[s]);
    r.scopes.emplace_back(names[s], scope_values(*found, t.at("cost")));
  }
  r.seconds = number_at(read_json_file(ms.dir / "timing.json"), "seconds");
  return r;
}

std::string summary_csv(const compare_config& c, const suite_results& results,
                        const significance& sig) {
  std::ostringstream os;
  os << "method,kind,scope,seeds";
  for (const auto& m : compare_metrics())
    os << ',' << m.name << "_mean," << m.name << "_ci95";
  for (const std::size_t k : sig.metrics) {
    const std::string n = compare_metrics()[k].name;
    os << ',' << n << "_welch_p," << n << "_welch_p_holm," << n << "_mwu_p," << n << "_mwu_p_holm,"
       << n << "_cliffs_delta";
  }
  os << '\n';
  const auto scopes = scope_names(c);
  for (std::size_t i = 0; i < c.methods.size(); ++i)
    for (std::size_t s = 0; s < scopes.size(); ++s) {
      os << c.methods[i].name << ',' << kind_name(c.methods[i].kind) << ',' << scopes[s] << ','
         << results[i].size();
      for (std::size_t k = 0; k < compare_metrics().size(); ++k) {
        const confidence_interval ci = seed_interval(results[i], s, k);
        os << ',' << format_double(ci.mean) << ',' << format_double(ci.half_width);
      }
      // The comparison of this method with the reference, if it is in the family.
      std::size_t found = sig.family.size();
      for (std::size_t f = 0; f < sig.family.size(); ++f)
        if (sig.family[f].against_reference && sig.family[f].a == i) found = f;
      for (std::size_t k = 0; k < sig.metrics.size(); ++k) {
        if (found == sig.family.size()) {
          os << ",,,,,";
          continue;
        }
        const comparison_cell& cell = sig.cells.at(s).at(k).at(found);
        os << ',' << format_double(cell.welch.p) << ',' << format_double(cell.welch_holm) << ','
           << format_double(cell.u.p) << ',' << format_double(cell.u_holm) << ','
           << format_double(cell.cliffs_delta);
      }
      os << '\n';
    }
  return os.str();
}

std::string comparisons_csv(const compare_config& c, const significance& sig) {
  std::ostringstream os;
  os << "scope,metric,method,versus,against_reference,n,n_versus,mean,mean_versus,welch_t,"
        "welch_df,welch_p,welch_p_holm,mwu_u,mwu_method,mwu_p,mwu_p_holm,cliffs_delta\n";
  const auto scopes = scope_names(c);
  for (std::size_t s = 0; s < sig.cells.size(); ++s)
    for (std::size_t k = 0; k < sig.metrics.size(); ++k)
      for (std::size_t f = 0; f < sig.family.size(); ++f) {
        const comparison& cmp = sig.family[f];
        const comparison_cell& x = sig.cells[s][k][f];
        os << scopes[s] << ',' << compare_metrics()[sig.metrics[k]].name << ','
           << c.methods[cmp.a].name << ',' << c.methods[cmp.b].name << ','
           << (cmp.against_reference ? "yes" : "no") << ',' << x.n_a << ',' << x.n_b << ','
           << format_double(x.mean_a) << ',' << format_double(x.mean_b) << ','
           << format_double(x.welch.t) << ',' << format_double(x.welch.df) << ','
           << format_double(x.welch.p) << ',' << format_double(x.welch_holm) << ','
           << format_double(x.u.u1) << ',' << method_text(x.u.method) << ',' << format_double(x.u.p)
           << ',' << format_double(x.u_holm) << ',' << format_double(x.cliffs_delta) << '\n';
      }
  return os.str();
}

namespace {

json ci_json(const confidence_interval& ci, const std::vector<double>& values) {
  json v = json::array();
  for (const double x : values)
    v.push_back(number(x));
  return {{"n", ci.n},
          {"mean", number(ci.mean)},
          {"sd", number(ci.sd)},
          {"ci95", number(ci.half_width)},
          {"low", number(ci.low)},
          {"high", number(ci.high)},
          {"values", v}};
}

json significance_json(const compare_config& c, const significance& sig) {
  json family = json::array();
  for (const auto& cmp : sig.family)
    family.push_back({{"method", c.methods[cmp.a].name},
                      {"versus", c.methods[cmp.b].name},
                      {"against_reference", cmp.against_reference}});
  json scopes = json::object();
  const auto names = scope_names(c);
  for (std::size_t s = 0; s < sig.cells.size(); ++s) {
    json metrics = json::object();
    for (std::size_t k = 0; k < sig.metrics.size(); ++k) {
      json rows = json::array();
      for (std::size_t f = 0; f < sig.family.size(); ++f) {
        const comparison_cell& x = sig.cells[s][k][f];
        rows.push_back({{"method", c.methods[sig.family[f].a].name},
                        {"versus", c.methods[sig.family[f].b].name},
                        {"n", x.n_a},
                        {"n_versus", x.n_b},
                        {"mean", number(x.mean_a)},
                        {"mean_versus", number(x.mean_b)},
                        {"welch",
                         {{"t", number(x.welch.t)},
                          {"df", number(x.welch.df)},
                          {"p", number(x.welch.p)},
                          {"p_holm", number(x.welch_holm)}}},
                        {"mann_whitney",
                         {{"u", number(x.u.u1)},
                          {"method", method_text(x.u.method)},
                          {"p", number(x.u.p)},
                          {"p_holm", number(x.u_holm)}}},
                        {"cliffs_delta", number(x.cliffs_delta)}});
      }
      metrics[compare_metrics()[sig.metrics[k]].name] = rows;
    }
    scopes[names[s]] = metrics;
  }
  return {{"reference", c.reference},
          {"family", family},
          {"tests",
           "two-sided Welch t-test (scipy.stats.ttest_ind, equal_var=False) and Mann-Whitney U "
           "test (scipy.stats.mannwhitneyu, method auto) over the seeds, undefined values left "
           "out; Holm's correction over the family of comparisons, per scope, metric and test; "
           "Cliff's delta of method against versus"},
          {"scopes", scopes}};
}

}  // namespace

json summary_json(const compare_config& c, const suite_results& results, const significance& sig) {
  json metrics = json::array();
  for (const auto& m : compare_metrics())
    metrics.push_back(
        {{"name", m.name}, {"label", m.label}, {"unit", m.unit}, {"tested", m.tested}});
  json methods = json::array();
  const auto scopes = scope_names(c);
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    const auto& m = c.methods[i];
    json per_scope = json::object();
    for (std::size_t s = 0; s < scopes.size(); ++s) {
      json cells = json::object();
      for (std::size_t k = 0; k < compare_metrics().size(); ++k) {
        std::vector<double> values;
        for (const auto& r : results[i])
          values.push_back(r.scopes.at(s).second.at(k));
        cells[compare_metrics()[k].name] = ci_json(seed_interval(results[i], s, k), values);
      }
      per_scope[scopes[s]] = cells;
    }
    methods.push_back(
        {{"name", m.name},
         {"label", m.label},
         {"kind", kind_name(m.kind)},
         {"source", m.kind == method_kind::controller ? m.controller : json(m.config.string())},
         {"features", m.features},
         {"scopes", per_scope}});
  }
  json scenario_refs = json::array();
  for (const auto& s : c.scenarios)
    scenario_refs.push_back(s);
  return {{"format", summary_format},
          {"version", report_format_version},
          {"description", c.description},
          {"seeds", c.seeds},
          {"quick", c.quick_applied},
          {"scoring", {{"source", c.scoring_source}, {"problem", c.scoring_problem}}},
          {"scenarios", scenario_refs},
          {"scopes", scopes},
          {"metrics", metrics},
          {"methods", methods},
          {"confidence",
           "95% two-sided, Student t with n - 1 degrees of freedom over the seeds; "
           "undefined values (no ball reached) left out"},
          {"comparisons", significance_json(c, sig)}};
}

std::string timing_csv(const compare_config& c, const suite_results& results) {
  std::ostringstream os;
  os << "method,seeds,seconds_mean,seconds_ci95,seconds_total\n";
  for (std::size_t i = 0; i < c.methods.size(); ++i) {
    std::vector<double> v;
    double total = 0.0;
    for (const auto& r : results[i]) {
      v.push_back(r.seconds);
      total += r.seconds;
    }
    const confidence_interval ci = mean_confidence_interval(v);
    os << c.methods[i].name << ',' << results[i].size() << ',' << format_double(ci.mean) << ','
       << format_double(ci.half_width) << ',' << format_double(total) << '\n';
  }
  return os.str();
}

void write_report(const compare_config& c, const compare_options& o,
                  const soccer::test_battery& battery,
                  const std::vector<std::vector<method_seed>>& plan) {
  suite_results results(c.methods.size());
  for (std::size_t i = 0; i < plan.size(); ++i)
    for (const auto& ms : plan[i])
      results[i].push_back(read_result(c, ms));
  const significance sig = compute_significance(c, results);
  write_file_atomic(o.out / "summary.csv", summary_csv(c, results, sig));
  write_file_atomic(o.out / "comparisons.csv", comparisons_csv(c, sig));
  write_file_atomic(o.out / "summary.json", dump_pretty(summary_json(c, results, sig)));
  write_file_atomic(o.out / "timing.csv", timing_csv(c, results));
  write_file_atomic(o.out / "README.md", readme(c, o, battery, results, sig));
}

}  // namespace gnp::compare
