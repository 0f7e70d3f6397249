#pragma once
// The JUnit XML of `fingergait regress --junit`: one testsuite per case (its eval command as a
// property, its eval's wall time), one testcase per expectation, a failure element for each
// expectation not met.

#include <string>
#include <vector>

#include "app/cli/regress/runner.h"
#include "app/cli/regress/suite.h"

namespace fg::cli::regress {

/// The XML document (declaration included) of `results` of `suite`.
std::string junit_xml(const Suite& suite, const std::vector<CaseResult>& results);

}  // namespace fg::cli::regress
