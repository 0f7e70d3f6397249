// The JUnit writer of `fingergait regress --junit` (app/cli/regress/junit.cpp) on a known result:
// two cases, three expectations, one of them failed; the XML is compared byte for byte.
#include "app/cli/regress/junit.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

using fg::cli::regress::CaseResult;
using fg::cli::regress::Expectation;
using fg::cli::regress::FieldKind;
using fg::cli::regress::junit_xml;
using fg::cli::regress::Suite;

TEST(JunitXml, KnownResultGivesKnownXml) {
  Suite suite;
  suite.file = "suite.json";
  suite.cases.resize(2);
  suite.cases[0].name = "knob-small";
  suite.cases[0].eval = {"--task", "knob", "--goals", "3"};
  suite.cases[1].name = "ball";
  suite.cases[1].eval = {"--task", "ball"};
  Expectation rate, drops, hash;
  rate.field = "success_rate";
  rate.min = 0.5;
  drops.field = "drops";
  drops.kind = FieldKind::kCount;
  drops.max = 0;
  hash.field = "state_hash";
  hash.kind = FieldKind::kHash;
  hash.equals = "0123456789abcdef";

  std::vector<CaseResult> results(2);
  results[0].suite_case = &suite.cases[0];
  results[0].wall_seconds = 1.23456;
  results[0].outcomes = {{&rate, 1.0, true}, {&drops, 2, false}};
  results[1].suite_case = &suite.cases[1];
  results[1].wall_seconds = 0.5;
  results[1].outcomes = {{&hash, "0123456789abcdef", true}};

  const std::string expected =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"suite.json\" tests=\"3\" failures=\"1\" errors=\"0\" "
      "time=\"1.735\">\n"
      "    <testsuite name=\"knob-small\" tests=\"2\" failures=\"1\" "
      "errors=\"0\" "
      "time=\"1.235\">\n"
      "        <properties>\n"
      "            <property name=\"eval\" value=\"fingergait eval --task knob "
      "--goals 3\"/>\n"
      "        </properties>\n"
      "        <testcase classname=\"knob-small\" name=\"success_rate\" "
      "time=\"0\"/>\n"
      "        <testcase classname=\"knob-small\" name=\"drops\" time=\"0\">\n"
      "            <failure message=\"knob-small: drops measured 2, expected "
      "&lt;= 0\" "
      "type=\"expectation\"/>\n"
      "        </testcase>\n"
      "    </testsuite>\n"
      "    <testsuite name=\"ball\" tests=\"1\" failures=\"0\" errors=\"0\" "
      "time=\"0.500\">\n"
      "        <properties>\n"
      "            <property name=\"eval\" value=\"fingergait eval --task "
      "ball\"/>\n"
      "        </properties>\n"
      "        <testcase classname=\"ball\" name=\"state_hash\" time=\"0\"/>\n"
      "    </testsuite>\n"
      "</testsuites>\n";
  EXPECT_EQ(junit_xml(suite, results), expected);
}

TEST(JunitXml, NoResultsIsAnEmptyTestsuites) {
  Suite suite;
  suite.file = "empty.json";
  const std::string xml = junit_xml(suite, {});
  EXPECT_NE(xml.find("<testsuites name=\"empty.json\" tests=\"0\" "
                     "failures=\"0\" errors=\"0\" "
                     "time=\"0.000\"/>"),
            std::string::npos)
      << xml;
}

}  // namespace
