#include "app/cli/regress/suite.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/cli/eval_command.h"
#include "engine/json_reader.h"

namespace fg::cli::regress {

// consecutive_successes and longest_streak need --sequential; the simulated and planner figures
// need --refine.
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

std::string pointer_token(const std::string& key) {
  std::string token;
  for (char c : key) token += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return token;
}

namespace {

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

}  // namespace

ValueSpans::ValueSpans(const std::string& text) : text_(text) {
  if (text_.rfind("\xEF\xBB\xBF", 0) == 0) i_ = 3;  // a byte order mark, skipped as by nlohmann
  value("");
}

void ValueSpans::space() {
  while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
}

void ValueSpans::skip_string() {
  for (++i_; i_ < text_.size() && text_[i_] != '"'; ++i_)
    if (text_[i_] == '\\') ++i_;
  ++i_;
}

void ValueSpans::value(const std::string& pointer) {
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

}  // namespace fg::cli::regress
