#include "app/cli/regress_command.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include <tinyxml2.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli_util.h"
#include "app/cli/eval_command.h"
#include "engine/asset_error.h"
#include "engine/file_util.h"
#include "engine/json_reader.h"

namespace fg::cli {

namespace {

struct RegressOptions {
  std::string suite;
  std::string junit;
  std::string json;
  bool update = false;
  int threads = 0;
};

enum class FieldKind { kNumber, kCount, kHash };

// Every field an eval summary can report (app/cli/eval_command.cpp builds it); nested objects
// by dotted path. consecutive_successes and longest_streak need --sequential; the simulated and
// planner figures need --refine.
const std::map<std::string, FieldKind>& summary_fields() {
  static const std::map<std::string, FieldKind> fields = {
      {"goals", FieldKind::kCount},
      {"success_rate", FieldKind::kNumber},
      {"success_rate_nontrivial", FieldKind::kNumber},
      {"median_time_to_goal", FieldKind::kNumber},
      {"p90_time_to_goal", FieldKind::kNumber},
      {"median_rotation_error", FieldKind::kNumber},
      {"p90_rotation_error", FieldKind::kNumber},
      {"median_position_error", FieldKind::kNumber},
      {"p90_position_error", FieldKind::kNumber},
      {"mean_cycles", FieldKind::kNumber},
      {"drops", FieldKind::kCount},
      {"already_met", FieldKind::kCount},
      {"episode_seconds", FieldKind::kNumber},
      {"wall_seconds", FieldKind::kNumber},
      {"episodes_per_second", FieldKind::kNumber},
      {"state_hash", FieldKind::kHash},
      {"consecutive_successes", FieldKind::kCount},
      {"longest_streak", FieldKind::kCount},
      {"pushes", FieldKind::kCount},
      {"simulated_seconds", FieldKind::kNumber},
      {"wall_per_simulated_second", FieldKind::kNumber},
      {"planner.cycles", FieldKind::kCount},
      {"planner.planned", FieldKind::kCount},
      {"planner.stored_better", FieldKind::kCount},
      {"planner.fell_back", FieldKind::kCount},
      {"planner.restarts", FieldKind::kCount},
      {"planner.rollouts", FieldKind::kCount},
  };
  return fields;
}

// How far --update puts a bound from the measured figure: an amount in the field's unit, or a
// fraction of the measured value ("10%").
struct Margin {
  double amount = 0;
  bool relative = false;
};

struct Expectation {
  std::string field;
  FieldKind kind = FieldKind::kNumber;
  std::optional<double> min, max;
  std::optional<nlohmann::json> equals;
  Margin margin;
  // JSON pointer of the expectation object in the suite, for --update.
  std::string pointer;
};

struct SuiteCase {
  std::string name;
  std::vector<std::string> eval;
  std::vector<Expectation> expect;
  std::function<nlohmann::json()> run;
  // "cases[NAME]": how errors name the case.
  std::string where;
};

struct Suite {
  std::string file;
  std::vector<SuiteCase> cases;
};

// A key as one JSON pointer token (RFC 6901: "~" as "~0", "/" as "~1").
std::string pointer_token(const std::string& key) {
  std::string token;
  for (char c : key) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return token;
}

void reject_unknown_keys(const JsonReader& r, const std::set<std::string>& known,
                         const std::string& what) {
  if (!r.raw().is_object()) r.fail("expected an object");
  for (const auto& item : r.raw().items()) {
    if (known.count(item.key())) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    JsonReader(item.value(), r.file(), (r.path().empty() ? "" : r.path() + ".") + item.key())
        .fail("unknown " + what + " (expected one of: " + list + ")");
  }
}

Margin read_margin(const JsonReader& r) {
  Margin m;
  if (r.raw().is_string()) {
    const std::string text = r.string();
    char* end = nullptr;
    const double percent = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || std::string(end) != "%" || !std::isfinite(percent) || percent < 0)
      r.fail("expected a number >= 0 or a percentage such as \"10%\"");
    m.amount = percent / 100;
    m.relative = true;
  } else {
    m.amount = r.number_in(0, 1e12);
  }
  return m;
}

bool is_hash_text(const nlohmann::json& v) {
  if (!v.is_string()) return false;
  const std::string s = v.get<std::string>();
  return s.size() == 16 && std::all_of(s.begin(), s.end(), [](char c) {
           return std::isdigit(static_cast<unsigned char>(c)) || (c >= 'a' && c <= 'f');
         });
}

Expectation read_expectation(const JsonReader& r, const std::string& field,
                             const Margin& default_margin) {
  Expectation e;
  e.field = field;
  const auto known = summary_fields().find(field);
  if (known == summary_fields().end()) {
    std::string list;
    for (const auto& f : summary_fields()) list += (list.empty() ? "" : ", ") + f.first;
    r.fail("unknown summary field (known: " + list + ")");
  }
  e.kind = known->second;
  reject_unknown_keys(r, {"min", "max", "equals", "margin"}, "expectation kind");
  if (!r.has("min") && !r.has("max") && !r.has("equals")) r.fail("expected min, max or equals");
  if (r.has("equals") && (r.has("min") || r.has("max")))
    r.fail("expected either equals or min/max, not both");
  if (e.kind == FieldKind::kHash) {
    if (!r.has("equals")) r.fail("a hash can only be expected to equal a value");
    if (!is_hash_text(r.at("equals").raw())) r.at("equals").fail("expected 16 hex digits");
    e.equals = r.at("equals").raw();
  } else if (r.has("equals")) {
    e.equals = r.at("equals").number();
  }
  if (r.has("min")) e.min = r.at("min").number();
  if (r.has("max")) e.max = r.at("max").number();
  if (e.min && e.max && *e.min > *e.max) r.fail("expected min <= max");
  e.margin = r.has("margin") ? read_margin(r.at("margin")) : default_margin;
  return e;
}

// Relative paths after these eval options are taken from the suite's folder, so a suite runs
// from any working directory.
std::vector<std::string> resolve_paths(std::vector<std::string> args,
                                       const std::filesystem::path& folder) {
  static const std::set<std::string> path_options = {"--goals-file", "--policy", "--assets"};
  auto resolve = [&](const std::string& p) {
    return p.empty() || std::filesystem::path(p).is_absolute() ? p : (folder / p).string();
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const size_t eq = args[i].find('=');
    if (eq != std::string::npos && path_options.count(args[i].substr(0, eq))) {
      args[i] = args[i].substr(0, eq + 1) + resolve(args[i].substr(eq + 1));
    } else if (path_options.count(args[i]) && i + 1 < args.size() &&
               args[i + 1].rfind("--", 0) != 0) {
      args[i + 1] = resolve(args[i + 1]);
      ++i;
    }
  }
  return args;
}

SuiteCase read_case(const JsonReader& indexed, const Margin& suite_margin,
                    const std::filesystem::path& folder, int threads, size_t index) {
  SuiteCase c;
  c.name = indexed.at("name").string();
  if (c.name.empty()) indexed.at("name").fail("expected a non-empty name");
  c.where = "cases[" + c.name + "]";
  const JsonReader r(indexed.raw(), indexed.file(), c.where);
  reject_unknown_keys(r, {"name", "description", "eval", "expect", "margin"}, "case field");
  const JsonReader eval = r.at("eval");
  if (eval.array_size() == 0) eval.fail("expected the arguments of `fingergait eval`");
  for (size_t i = 0; i < eval.array_size(); ++i) {
    const std::string arg = eval.at(i).string();
    // A figure must not depend on the thread count: regress --threads sets it for every case.
    if (arg == "--threads" || arg.rfind("--threads=", 0) == 0)
      eval.at(i).fail("--threads belongs to regress (results do not depend on it)");
    c.eval.push_back(arg);
  }
  std::vector<std::string> args = resolve_paths(c.eval, folder);
  if (threads > 0) {
    args.push_back("--threads");
    args.push_back(std::to_string(threads));
  }
  try {
    c.run = parse_eval_arguments(args);
  } catch (const CLI::ParseError& e) {
    eval.fail(std::string("bad eval arguments: ") + e.what());
  }
  const Margin margin = r.has("margin") ? read_margin(r.at("margin")) : suite_margin;
  const JsonReader expect = r.at("expect");
  if (!expect.raw().is_object() || expect.raw().empty())
    expect.fail("expected an object of summary fields and their expectations");
  for (const auto& item : expect.raw().items()) {
    Expectation e = read_expectation(expect.at(item.key()), item.key(), margin);
    e.pointer = "/cases/" + std::to_string(index) + "/expect/" + pointer_token(item.key());
    c.expect.push_back(std::move(e));
  }
  return c;
}

// Byte range of every value of a JSON text (one that parses), keyed by its JSON pointer: lets
// --update replace expectation values and leave every other byte of the file as it was.
class ValueSpans {
 public:
  explicit ValueSpans(const std::string& text) : text_(text) {
    if (text_.rfind("\xEF\xBB\xBF", 0) == 0) i_ = 3;  // a byte order mark, skipped as by nlohmann
    value("");
  }
  const std::map<std::string, std::pair<size_t, size_t>>& spans() const { return spans_; }

 private:
  void space() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
  }
  void skip_string() {
    for (++i_; i_ < text_.size() && text_[i_] != '"'; ++i_)
      if (text_[i_] == '\\') ++i_;
    ++i_;
  }
  void value(const std::string& pointer) {
    space();
    const size_t begin = i_;
    const char c = text_[i_];
    if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++i_;
      space();
      for (size_t index = 0; text_[i_] != close; ++index) {
        std::string child = std::to_string(index);
        if (c == '{') {
          const size_t key_begin = i_;
          skip_string();
          child = nlohmann::json::parse(text_.substr(key_begin, i_ - key_begin)).get<std::string>();
          space();
          ++i_;  // ':'
        }
        value(pointer + "/" + pointer_token(child));
        space();
        if (text_[i_] == ',') ++i_;
        space();
      }
      ++i_;
    } else if (c == '"') {
      skip_string();
    } else {
      while (i_ < text_.size() && !std::strchr(",]} \t\r\n", text_[i_])) ++i_;
    }
    spans_[pointer] = {begin, i_};
  }

  const std::string& text_;
  size_t i_ = 0;
  std::map<std::string, std::pair<size_t, size_t>> spans_;
};

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Reads and checks the whole suite, eval arguments included, before anything runs.
Suite read_suite(const std::string& file, int threads) {
  const nlohmann::json doc = JsonReader::parse_file(file);
  const JsonReader root(doc, file);
  reject_unknown_keys(root, {"description", "cases", "margin"}, "suite field");
  const Margin margin = root.has("margin") ? read_margin(root.at("margin")) : Margin{};
  const JsonReader cases = root.at("cases");
  if (cases.array_size() == 0) cases.fail("expected at least one case");
  Suite suite;
  suite.file = file;
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  std::set<std::string> names;
  for (size_t i = 0; i < cases.array_size(); ++i) {
    SuiteCase c = read_case(cases.at(i), margin, folder, threads, i);
    if (!names.insert(c.name).second) cases.at(i).at("name").fail("duplicate case name");
    suite.cases.push_back(std::move(c));
  }
  // Expectations in the order the file gives them (the parsed object sorts its keys).
  const ValueSpans spans(read_text(file));
  for (SuiteCase& c : suite.cases)
    std::sort(c.expect.begin(), c.expect.end(), [&](const Expectation& a, const Expectation& b) {
      return spans.spans().at(a.pointer).first < spans.spans().at(b.pointer).first;
    });
  return suite;
}

// ---- checking ----

struct Outcome {
  const Expectation* expectation = nullptr;
  nlohmann::json measured;
  bool pass = false;
};

struct CaseResult {
  const SuiteCase* suite_case = nullptr;
  nlohmann::json summary;
  double wall_seconds = 0;
  std::vector<Outcome> outcomes;
};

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
                       "longest_streak need --sequential, planner and simulated figures --refine)");
    }
    result.outcomes.push_back({&e, *measured, meets(e, *measured)});
  }
  return result;
}

// ---- output ----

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

std::string failure_message(const CaseResult& r, const Outcome& o) {
  return r.suite_case->name + ": " + o.expectation->field + " measured " + value_text(o.measured) +
         ", expected " + expected_text(*o.expectation);
}

// Seconds as JUnit's time attribute, to the millisecond.
std::string seconds_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", seconds);
  return buf;
}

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

int regress(const RegressOptions& o) {
  const Suite suite = read_suite(o.suite, o.threads);
  // Opened before any eval runs, so an unwritable path fails at once.
  std::optional<AtomicFileWriter> junit, json;
  if (!o.junit.empty()) junit.emplace(o.junit);
  if (!o.json.empty()) json.emplace(o.json);

  std::vector<CaseResult> results;
  for (const SuiteCase& c : suite.cases) results.push_back(run_case(suite, c));

  print_table(results, std::cout);
  std::vector<std::string> failures;
  size_t total = 0;
  for (const CaseResult& r : results)
    for (const Outcome& o : r.outcomes) {
      ++total;
      if (!o.pass) failures.push_back(failure_message(r, o));
    }
  if (junit) {
    junit->append(junit_xml(suite, results));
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
  CLI::App* cmd = app.add_subcommand(
      "regress",
      "Run a suite of evals and check their summaries (exit 0 pass, 1 fail, 2 bad suite)");
  cmd->add_option("suite", opts->suite, "Suite file (JSON; format in the README)")->required();
  cmd->add_option("--junit", opts->junit, "Also write the results as JUnit XML to this file");
  cmd->add_option("--json", opts->json,
                  "Also write the results (with each case's eval summary) as JSON to this file");
  cmd->add_flag("--update", opts->update,
                "Rewrite the suite's expectations from the measured figures, each bound the "
                "suite's margin away from them");
  add_threads_option(*cmd, opts->threads,
                     "Episodes in parallel in each eval (default: all cores; results do not "
                     "depend on it)");
  cmd->callback([opts, &action] { action = [opts] { return regress(*opts); }; });
}

}  // namespace fg::cli
