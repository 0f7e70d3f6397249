// The suite reader of `fingergait regress` (app/cli/regress/suite.cpp) on its own: a good suite
// reads back with its expectations in file order and its margins; a bad field is one line naming
// the file, the case and the field; ValueSpans finds every value's bytes.
#include "app/cli/regress/suite.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/asset_error.h"

namespace {

namespace fs = std::filesystem;
using fg::cli::regress::FieldKind;
using fg::cli::regress::read_suite;
using fg::cli::regress::Suite;
using fg::cli::regress::ValueSpans;

class SuiteReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fg_suite_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) {
    const fs::path path = dir_ / "suite.json";
    std::ofstream(path) << text;
    return path.string();
  }

  // The message read_suite throws for `text`, or "" when it reads.
  std::string error_of(const std::string& text) {
    const std::string file = write(text);
    try {
      read_suite(file, 0);
    } catch (const fg::AssetError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// One case with `expect` as its expectations.
std::string suite_with(const std::string& expect) {
  return R"({"cases": [{"name": "knob-small", "eval": ["--task", "knob", "--goals", "3"],
             "expect": )" +
         expect + "}]}";
}

TEST_F(SuiteReader, ReadsCasesWithExpectationsInFileOrder) {
  const std::string file = write(R"({"margin": "10%", "cases": [
      {"name": "a", "eval": ["--task", "knob", "--goals", "3", "--seed", "1"],
       "expect": {"success_rate": {"min": 0.5}, "drops": {"max": 0, "margin": 2},
                  "state_hash": {"equals": "0123456789abcdef"}}},
      {"name": "b", "eval": ["--task", "knob", "--goals", "1"], "margin": 0.25,
       "expect": {"mean_cycles": {"min": 1, "max": 4}}}]})");
  const Suite suite = read_suite(file, 2);
  EXPECT_EQ(suite.file, file);
  ASSERT_EQ(suite.cases.size(), 2u);
  const auto& a = suite.cases[0];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.where, "cases[a]");
  EXPECT_EQ(a.eval, (std::vector<std::string>{"--task", "knob", "--goals", "3", "--seed", "1"}));
  EXPECT_TRUE(a.run);
  ASSERT_EQ(a.expect.size(), 3u);
  // The file's order, not the parsed object's sorted one.
  EXPECT_EQ(a.expect[0].field, "success_rate");
  EXPECT_EQ(a.expect[1].field, "drops");
  EXPECT_EQ(a.expect[2].field, "state_hash");
  EXPECT_EQ(a.expect[0].kind, FieldKind::kNumber);
  EXPECT_EQ(a.expect[1].kind, FieldKind::kCount);
  EXPECT_EQ(a.expect[2].kind, FieldKind::kHash);
  EXPECT_EQ(*a.expect[0].min, 0.5);
  EXPECT_FALSE(a.expect[0].max);
  EXPECT_TRUE(a.expect[0].margin.relative);
  EXPECT_DOUBLE_EQ(a.expect[0].margin.amount, 0.1);
  EXPECT_FALSE(a.expect[1].margin.relative);
  EXPECT_EQ(a.expect[1].margin.amount, 2);
  EXPECT_EQ(a.expect[2].equals->get<std::string>(), "0123456789abcdef");
  EXPECT_EQ(a.expect[1].pointer, "/cases/0/expect/drops");
  const auto& b = suite.cases[1];
  ASSERT_EQ(b.expect.size(), 1u);
  EXPECT_EQ(*b.expect[0].min, 1);
  EXPECT_EQ(*b.expect[0].max, 4);
  EXPECT_FALSE(b.expect[0].margin.relative);
  EXPECT_EQ(b.expect[0].margin.amount, 0.25);
}

TEST_F(SuiteReader, BadFieldIsOneLineNamingFileCaseAndField) {
  const std::string file = (dir_ / "suite.json").string();
  const std::string message = error_of(suite_with(R"({"succes_rate": {"min": 1}})"));
  EXPECT_EQ(message.rfind(file + ": cases[knob-small].expect.succes_rate: unknown summary field "
                                 "(known: ",
                          0),
            0u)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST_F(SuiteReader, EveryKindOfBadFieldIsNamed) {
  const std::string file = (dir_ / "suite.json").string();
  const std::pair<std::string, std::string> cases[] = {
      {suite_with(R"({"drops": {"below": 1}})"),
       "cases[knob-small].expect.drops.below: unknown expectation kind"},
      {suite_with(R"({"drops": {"min": 3, "max": 1}})"),
       "cases[knob-small].expect.drops: expected min <= max"},
      {suite_with(R"({"state_hash": {"min": 1}})"),
       "cases[knob-small].expect.state_hash: a hash can only be expected to "
       "equal a value"},
      {suite_with(R"({"state_hash": {"equals": "xyz"}})"),
       "cases[knob-small].expect.state_hash.equals: expected 16 hex digits"},
      {suite_with(R"({"drops": {"max": 0, "margin": "ten"}})"),
       "cases[knob-small].expect.drops.margin: expected a number >= 0 or a "
       "percentage"},
      {suite_with("{}"), "cases[knob-small].expect: expected an object of summary fields"},
      {R"({"cases": [], "tolerance": 1})", "tolerance: unknown suite field"},
      {R"({"cases": [{"name": "a", "eval": ["--task", "knob"], "expect": {"drops": {"max": 0}}}]})",
       "cases[a].eval: bad eval arguments: "},
      {R"({"cases": []})", "cases: expected at least one case"},
      {R"({"cases": [{"name": "a", "eval": ["--task", "knob", "--threads", "2"],
                      "expect": {"drops": {"max": 0}}}]})",
       "cases[a].eval[2]: --threads belongs to regress"},
      {R"({"cases": [{"name": "a", "eval": ["--goals", "1"], "expect": {"drops": {"max": 0}}},
                     {"name": "a", "eval": ["--goals", "1"], "expect": {"drops": {"max": 0}}}]})",
       "cases[1].name: duplicate case name"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    EXPECT_EQ(message.rfind(file + ": " + expected, 0), 0u) << message << "\nfor " << text;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ValueSpans, FindsTheBytesOfEveryValueByPointer) {
  const std::string text = R"({"a": [1, "x/y", {"b~c": true}], "d/e": -2.5e3})";
  const ValueSpans spans(text);
  auto at = [&](const std::string& pointer) {
    const auto [begin, end] = spans.spans().at(pointer);
    return text.substr(begin, end - begin);
  };
  EXPECT_EQ(at(""), text);
  EXPECT_EQ(at("/a/0"), "1");
  EXPECT_EQ(at("/a/1"), "\"x/y\"");
  EXPECT_EQ(at("/a/2/b~0c"), "true");
  EXPECT_EQ(at("/d~1e"), "-2.5e3");
}

}  // namespace
