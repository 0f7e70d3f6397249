#include "app/cli/regress/junit.h"

#include <cstdio>

#include <tinyxml2.h>

namespace fg::cli::regress {

namespace {

// Seconds as JUnit's time attribute, to the millisecond.
std::string seconds_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", seconds);
  return buf;
}

}  // namespace

std::string junit_xml(const Suite& suite, const std::vector<CaseResult>& results) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* suites = doc.NewElement("testsuites");
  doc.InsertEndChild(suites);
  suites->SetAttribute("name", suite.file.c_str());
  int tests = 0, failures = 0;
  double seconds = 0;
  for (const CaseResult& r : results) {
    tinyxml2::XMLElement* ts = suites->InsertNewChildElement("testsuite");
    int case_failures = 0;
    for (const Outcome& o : r.outcomes) case_failures += o.pass ? 0 : 1;
    ts->SetAttribute("name", r.suite_case->name.c_str());
    ts->SetAttribute("tests", static_cast<int>(r.outcomes.size()));
    ts->SetAttribute("failures", case_failures);
    ts->SetAttribute("errors", 0);
    ts->SetAttribute("time", seconds_text(r.wall_seconds).c_str());
    tinyxml2::XMLElement* props = ts->InsertNewChildElement("properties");
    tinyxml2::XMLElement* prop = props->InsertNewChildElement("property");
    std::string command = "fingergait eval";
    for (const std::string& a : r.suite_case->eval) command += " " + a;
    prop->SetAttribute("name", "eval");
    prop->SetAttribute("value", command.c_str());
    for (const Outcome& o : r.outcomes) {
      tinyxml2::XMLElement* tc = ts->InsertNewChildElement("testcase");
      tc->SetAttribute("classname", r.suite_case->name.c_str());
      tc->SetAttribute("name", o.expectation->field.c_str());
      // The eval's time belongs to its case; each check itself takes no time.
      tc->SetAttribute("time", "0");
      if (!o.pass) {
        tinyxml2::XMLElement* failure = tc->InsertNewChildElement("failure");
        failure->SetAttribute("message", failure_message(r, o).c_str());
        failure->SetAttribute("type", "expectation");
      }
    }
    tests += static_cast<int>(r.outcomes.size());
    failures += case_failures;
    seconds += r.wall_seconds;
  }
  suites->SetAttribute("tests", tests);
  suites->SetAttribute("failures", failures);
  suites->SetAttribute("errors", 0);
  suites->SetAttribute("time", seconds_text(seconds).c_str());
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace fg::cli::regress
