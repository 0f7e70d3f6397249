#pragma once
// Runs the cases of a regress suite (app/cli/regress/suite.h) and checks each expectation against
// the field its eval's summary reports, plus the texts the outputs describe results with.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/regress/suite.h"

namespace fg::cli::regress {

/// One expectation checked.
struct Outcome {
  const Expectation* expectation = nullptr;
  nlohmann::json measured;
  bool pass = false;
};

/// One case run: its eval summary, the wall time of its eval and every expectation checked.
struct CaseResult {
  const SuiteCase* suite_case = nullptr;
  nlohmann::json summary;
  double wall_seconds = 0;
  std::vector<Outcome> outcomes;
};

/// The summary field at a dotted path ("planner.cycles"), or null when it is not reported.
const nlohmann::json* find_field(const nlohmann::json& summary, const std::string& field);

/// Whether `measured` meets `e` (a hash: equal text; a number: equal or within min/max).
bool meets(const Expectation& e, const nlohmann::json& measured);

/// Runs `c`'s eval and checks its expectations. An eval that cannot start, or a summary without an
/// expected field, is a bad suite: AssetError naming the case's field in `suite.file`.
CaseResult run_case(const Suite& suite, const SuiteCase& c);

/// A number to 6 significant digits.
std::string number_text(double v);
/// A measured or expected value as the table shows it.
std::string value_text(const nlohmann::json& v);
/// "= v", "in [a, b]", ">= a" or "<= b".
std::string expected_text(const Expectation& e);
/// "CASE: FIELD measured V, expected E".
std::string failure_message(const CaseResult& r, const Outcome& o);

}  // namespace fg::cli::regress
