#pragma once
// The suite format of `fingergait regress` (README "Suite format") and its reader: cases of eval
// arguments with expectations on fields of the eval summary. read_suite checks the whole file, eval
// arguments included, before anything runs; a bad field is one AssetError line naming the file, the
// case and the field.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace fg::cli::regress {

enum class FieldKind { kNumber, kCount, kHash };

/// Every field an eval summary can report (app/cli/eval_command.cpp builds it); nested objects by
/// dotted path.
const std::map<std::string, FieldKind>& summary_fields();

/// How far --update puts a bound from the measured figure: an amount in the field's unit, or a
/// fraction of the measured value ("10%").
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
  /// JSON pointer of the expectation object in the suite, for --update.
  std::string pointer;
};

struct SuiteCase {
  std::string name;
  std::vector<std::string> eval;
  std::vector<Expectation> expect;
  /// Runs the case's eval and returns its report.
  std::function<nlohmann::json()> run;
  /// "cases[NAME]": how errors name the case.
  std::string where;
};

struct Suite {
  std::string file;
  std::vector<SuiteCase> cases;
};

/// Reads and checks the whole suite, eval arguments included (each gets `--threads threads` when
/// threads > 0), before anything runs. Throws AssetError "<file>: <field>: <what>".
Suite read_suite(const std::string& file, int threads);

/// A key as one JSON pointer token (RFC 6901: "~" as "~0", "/" as "~1").
std::string pointer_token(const std::string& key);

/// The bytes of `file` (empty when it cannot be read).
std::string read_text(const std::string& file);

/// Byte range of every value of a JSON text (one that parses), keyed by its JSON pointer: lets
/// --update replace expectation values and leave every other byte of the file as it was.
class ValueSpans {
 public:
  explicit ValueSpans(const std::string& text);
  const std::map<std::string, std::pair<size_t, size_t>>& spans() const { return spans_; }

 private:
  void space();
  void skip_string();
  void value(const std::string& pointer);

  const std::string& text_;
  size_t i_ = 0;
  std::map<std::string, std::pair<size_t, size_t>> spans_;
};

}  // namespace fg::cli::regress
