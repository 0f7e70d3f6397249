#include "app/cli/regress/runner.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <sstream>

#include "engine/asset_error.h"

namespace fg::cli::regress {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return number_text(v.get<double>());
  return v.dump();
}

std::string expected_text(const Expectation& e) {
  if (e.equals) return "= " + value_text(*e.equals);
  if (e.min && e.max) return "in [" + number_text(*e.min) + ", " + number_text(*e.max) + "]";
  if (e.min) return ">= " + number_text(*e.min);
  return "<= " + number_text(*e.max);
}

const nlohmann::json* find_field(const nlohmann::json& summary, const std::string& field) {
  const nlohmann::json* v = &summary;
  std::stringstream parts(field);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!v->is_object() || !v->contains(part)) return nullptr;
    v = &(*v)[part];
  }
  return v;
}

bool meets(const Expectation& e, const nlohmann::json& measured) {
  if (e.kind == FieldKind::kHash) return measured == *e.equals;
  if (!measured.is_number()) return false;
  const double v = measured.get<double>();
  if (e.equals) return v == e.equals->get<double>();
  return (!e.min || v >= *e.min) && (!e.max || v <= *e.max);
}

CaseResult run_case(const Suite& suite, const SuiteCase& c) {
  CaseResult result;
  result.suite_case = &c;
  const auto start = std::chrono::steady_clock::now();
  nlohmann::json report;
  try {
    report = c.run();
  } catch (const std::exception& e) {
    // An eval that cannot start (a missing goals file, a policy that does not load) is a bad
    // suite, named by the case.
    throw AssetError(suite.file, c.where + ".eval", e.what());
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.summary = report["summary"];
  for (const Expectation& e : c.expect) {
    const nlohmann::json* measured = find_field(result.summary, e.field);
    if (!measured) {
      throw AssetError(suite.file, c.where + ".expect." + e.field,
                       "this case's eval does not report it (consecutive_successes and "
                       "longest_streak need --sequential, planner and simulated figures "
                       "--refine)");
    }
    result.outcomes.push_back({&e, *measured, meets(e, *measured)});
  }
  return result;
}

std::string failure_message(const CaseResult& r, const Outcome& o) {
  return r.suite_case->name + ": " + o.expectation->field + " measured " + value_text(o.measured) +
         ", expected " + expected_text(*o.expectation);
}

}  // namespace fg::cli::regress
