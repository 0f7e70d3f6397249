#include "app/cli/regress_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/cli_util.h"
#include "app/cli/regress/junit.h"
#include "app/cli/regress/runner.h"
#include "app/cli/regress/suite.h"
#include "engine/file_util.h"

// The parts: the suite format and its reader (regress/suite.h), the runner that checks each case's
// expectations (regress/runner.h) and the JUnit writer (regress/junit.h). Here: the table, the JSON
// results, --update and the command itself.

namespace fg::cli {

namespace {

using regress::CaseResult;
using regress::Expectation;
using regress::expected_text;
using regress::failure_message;
using regress::FieldKind;
using regress::Outcome;
using regress::read_text;
using regress::Suite;
using regress::SuiteCase;
using regress::value_text;
using regress::ValueSpans;

struct RegressOptions {
  std::string suite;
  std::string junit;
  std::string json;
  bool update = false;
  int threads = 0;
};

// ---- output ----

nlohmann::json expected_json(const Expectation& e) {
  auto number = [&e](double v) {
    return e.kind == FieldKind::kCount && v == std::floor(v)
               ? nlohmann::json(static_cast<long long>(v))
               : nlohmann::json(v);
  };
  nlohmann::json j = nlohmann::json::object();
  if (e.min) j["min"] = number(*e.min);
  if (e.max) j["max"] = number(*e.max);
  if (e.equals) j["equals"] = e.kind == FieldKind::kHash ? *e.equals : number(*e.equals);
  return j;
}

void print_table(const std::vector<CaseResult>& results, std::ostream& out) {
  std::vector<std::array<std::string, 5>> rows = {
      {"case", "field", "expected", "measured", "result"}};
  for (const CaseResult& r : results)
    for (const Outcome& o : r.outcomes)
      rows.push_back({r.suite_case->name, o.expectation->field, expected_text(*o.expectation),
                      value_text(o.measured), o.pass ? "pass" : "FAIL"});
  std::array<size_t, 5> width{};
  for (const auto& row : rows)
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  for (const auto& row : rows) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      line += row[i];
      if (i + 1 < row.size()) line += std::string(width[i] - row[i].size() + 2, ' ');
    }
    out << line << "\n";
  }
}

nlohmann::json results_json(const Suite& suite, const std::vector<CaseResult>& results) {
  int passed = 0, failed = 0;
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseResult& r : results) {
    nlohmann::json expectations = nlohmann::json::array();
    bool all = true;
    for (const Outcome& o : r.outcomes) {
      expectations.push_back({{"field", o.expectation->field},
                              {"expected", expected_json(*o.expectation)},
                              {"expected_text", expected_text(*o.expectation)},
                              {"measured", o.measured},
                              {"pass", o.pass}});
      (o.pass ? passed : failed) += 1;
      all = all && o.pass;
    }
    cases.push_back({{"name", r.suite_case->name},
                     {"eval", r.suite_case->eval},
                     {"pass", all},
                     {"wall_seconds", r.wall_seconds},
                     {"expectations", expectations},
                     {"summary", r.summary}});
  }
  return {{"format", "fingergait-regress/1"},
          {"suite", suite.file},
          {"passed", passed},
          {"failed", failed},
          {"cases", cases}};
}

// ---- --update ----

// `v` to 4 significant digits, rounded away from the measured figure so a bound stays on the
// side it guards.
double round_outward(double v, bool up) {
  if (v == 0 || !std::isfinite(v)) return v;
  const double scale = std::pow(10.0, 3 - std::floor(std::log10(std::abs(v))));
  const double scaled = v * scale;
  return (up ? std::ceil(scaled - 1e-6) : std::floor(scaled + 1e-6)) / scale;
}

nlohmann::json bound_value(const Expectation& e, double measured, bool upper) {
  const double margin = e.margin.relative ? e.margin.amount * std::abs(measured) : e.margin.amount;
  const double bound = upper ? measured + margin : measured - margin;
  // Counts are never negative, so a lower bound stops at 0.
  if (e.kind == FieldKind::kCount)
    return static_cast<long long>(upper ? std::ceil(bound - 1e-9)
                                        : std::max(0.0, std::floor(bound + 1e-9)));
  return round_outward(bound, upper);
}

// Rewrites the expectations from the measured figures (min: measured - margin, max: measured +
// margin, equals: measured) in the suite's text; returns the lines saying what changed.
std::vector<std::string> update_suite(const Suite& suite, const std::vector<CaseResult>& results) {
  std::string text = read_text(suite.file);
  const ValueSpans spans(text);
  struct Edit {
    std::pair<size_t, size_t> span;
    std::string value;
  };
  std::vector<Edit> edits;
  std::vector<std::string> changes;
  for (const CaseResult& r : results) {
    for (const Outcome& o : r.outcomes) {
      const Expectation& e = *o.expectation;
      std::vector<std::pair<std::string, nlohmann::json>> values;
      if (e.equals) values.push_back({"equals", o.measured});
      if (e.min) values.push_back({"min", bound_value(e, o.measured.get<double>(), false)});
      if (e.max) values.push_back({"max", bound_value(e, o.measured.get<double>(), true)});
      for (const auto& [kind, value] : values) {
        const std::string old = value_text(kind == "equals" ? *e.equals
                                           : kind == "min"  ? nlohmann::json(*e.min)
                                                            : nlohmann::json(*e.max));
        edits.push_back({spans.spans().at(e.pointer + "/" + kind), value.dump()});
        if (old != value_text(value))
          changes.push_back(r.suite_case->name + " " + e.field + " " + kind + ": " + old + " -> " +
                            value_text(value));
      }
    }
  }
  std::sort(edits.begin(), edits.end(),
            [](const Edit& a, const Edit& b) { return a.span.first > b.span.first; });
  for (const Edit& e : edits) text.replace(e.span.first, e.span.second - e.span.first, e.value);
  write_file_atomically(suite.file, text);
  return changes;
}

int run_regress(const RegressOptions& o) {
  const Suite suite = regress::read_suite(o.suite, o.threads);
  // Opened before any eval runs, so an unwritable path fails at once.
  std::optional<AtomicFileWriter> junit, json;
  if (!o.junit.empty()) junit.emplace(o.junit);
  if (!o.json.empty()) json.emplace(o.json);

  std::vector<CaseResult> results;
  for (const SuiteCase& c : suite.cases) results.push_back(regress::run_case(suite, c));

  print_table(results, std::cout);
  std::vector<std::string> failures;
  size_t total = 0;
  for (const CaseResult& r : results)
    for (const Outcome& o : r.outcomes) {
      ++total;
      if (!o.pass) failures.push_back(failure_message(r, o));
    }
  if (junit) {
    junit->append(regress::junit_xml(suite, results));
    junit->commit();
  }
  if (json) {
    json->append(results_json(suite, results).dump(2) + "\n");
    json->commit();
  }
  std::cout << "regress: " << total - failures.size() << " of " << total
            << " expectations passed in " << results.size()
            << (results.size() == 1 ? " case\n" : " cases\n");
  for (const std::string& f : failures) std::cout << "FAILED " << f << "\n";
  if (o.update) {
    const std::vector<std::string> changes = update_suite(suite, results);
    for (const std::string& c : changes) std::cout << "updated " << c << "\n";
    std::cout << "regress: rewrote " << suite.file << "; " << changes.size()
              << " expectation values changed\n";
    return 0;
  }
  return failures.empty() ? 0 : 1;
}

}  // namespace

void add_regress_command(CLI::App& app, std::function<int()>& action) {
  auto opts = std::make_shared<RegressOptions>();
  CLI::App* cmd = app.add_subcommand("regress",
                                     "Run a suite of evals and check their summaries (exit 0 pass, "
                                     "1 fail, 2 bad suite)");
  cmd->add_option("suite", opts->suite, "Suite file (JSON; format in the README)")->required();
  cmd->add_option("--junit", opts->junit, "Also write the results as JUnit XML to this file");
  cmd->add_option("--json", opts->json,
                  "Also write the results (with each case's eval summary) as "
                  "JSON to this file");
  cmd->add_flag("--update", opts->update,
                "Rewrite the suite's expectations from the measured figures, "
                "each bound the "
                "suite's margin away from them");
  add_threads_option(*cmd, opts->threads,
                     "Episodes in parallel in each eval (default: all cores; results do not "
                     "depend on it)");
  cmd->callback([opts, &action] { action = [opts] { return run_regress(*opts); }; });
}

}  // namespace fg::cli
