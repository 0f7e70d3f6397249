// Checked JSON access: every failure is one line "<file>: <field path>: <expectation>".

#include "engine/json_reader.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace fg {
namespace {

using nlohmann::json;

// The message of the AssetError that `f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const AssetError& e) {
    return e.what();
  }
  return "";
}

class JsonReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fg_json_reader_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  std::filesystem::path dir_;
};

const json kDoc = json::parse(R"({
  "a": {"b": [1, 2, {"c": 3.5}]},
  "n": 2.5, "i": 7, "s": "text", "t": true, "z": null, "str_nan": "NaN",
  "v3": [1, 2, 3]
})");

TEST_F(JsonReaderTest, ParsesAFile) {
  const json doc = JsonReader::parse_file(write("ok.json", R"({"x": [1, 2]})"));
  EXPECT_EQ(doc.at("x").size(), 2u);
}

TEST_F(JsonReaderTest, MissingFileNamesIt) {
  const std::string path = (dir_ / "absent.json").string();
  EXPECT_EQ(error_of([&] { JsonReader::parse_file(path); }), path + ": cannot open file");
}

TEST_F(JsonReaderTest, SyntaxErrorsNameFileAndPosition) {
  for (const char* text : {R"({"x": NaN})", R"({"x": [1, 2)", R"({"x": 1,})", ""}) {
    SCOPED_TRACE(text);
    const std::string path = write("bad.json", text);
    const std::string e = error_of([&] { JsonReader::parse_file(path); });
    EXPECT_EQ(e.rfind(path + ": invalid JSON: ", 0), 0u) << e;
    EXPECT_NE(e.find("line"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// Engine bug (json_reader.cpp, parse_file): nlohmann reports a number too large for a double
// as out_of_range.406, not parse_error, so it escapes as a raw nlohmann exception without the
// file name. Enable once parse_file turns every nlohmann::json::exception into an AssetError.
TEST_F(JsonReaderTest, OverflowingNumberIsAnAssetErrorNamingTheFile) {
  const std::string path = write("overflow.json", R"({"x": 1e400})");
  const std::string e = error_of([&] { JsonReader::parse_file(path); });
  EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

TEST(JsonReader, PathsAreDotted) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(r.at("a").at("b").at(2).at("c").path(), "a.b[2].c");
  EXPECT_DOUBLE_EQ(r.at("a").at("b").at(2).at("c").number(), 3.5);
  EXPECT_EQ(r.at("a").file(), "f.json");
  EXPECT_TRUE(r.has("n"));
  EXPECT_FALSE(r.has("nope"));
  EXPECT_FALSE(r.at("n").has("n"));
}

TEST(JsonReader, MissingFieldNamesItsPath) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(error_of([&] { r.at("a").at("b").at(2).at("d"); }),
            "f.json: a.b[2].d: missing required field");
  EXPECT_EQ(error_of([&] { r.at("a").at("b").at(5); }),
            "f.json: a.b: expected at least 6 elements");
  EXPECT_EQ(error_of([&] { r.at("n").at("x"); }), "f.json: n: expected an object");
  EXPECT_EQ(error_of([&] { r.at("n").at(0); }), "f.json: n: expected an array");
}

TEST(JsonReader, NumbersMustBeFiniteNumbers) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(error_of([&] { r.at("z").number(); }), "f.json: z: expected a number, got null");
  EXPECT_EQ(error_of([&] { r.at("str_nan").number(); }),
            "f.json: str_nan: expected a number, got string");
  EXPECT_EQ(error_of([&] { r.at("t").number(); }), "f.json: t: expected a number, got boolean");
  // Infinity cannot come from a file (see below) but can from a document built in code.
  const json inf = {{"big", std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(error_of([&] { JsonReader(inf, "f.json").at("big").number(); }),
            "f.json: big: expected a finite number");
  EXPECT_DOUBLE_EQ(r.at("i").number(), 7.0);
}

TEST(JsonReader, RangesArePhrasedWithTheValue) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_DOUBLE_EQ(r.at("n").number_in(2.5, 3), 2.5);
  EXPECT_EQ(error_of([&] { r.at("n").number_in(0, 1); }),
            "f.json: n: expected a number in [0, 1], got 2.5");
  EXPECT_DOUBLE_EQ(r.at("n").positive(), 2.5);
  const json negative = json::parse(R"({"m": -0.01, "zero": 0})");
  const JsonReader rn(negative, "g.json");
  EXPECT_EQ(error_of([&] { rn.at("m").positive(); }),
            "g.json: m: expected a positive number, got -0.01");
  EXPECT_EQ(error_of([&] { rn.at("zero").positive(); }),
            "g.json: zero: expected a positive number, got 0");
}

TEST(JsonReader, IntegersBooleansStrings) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(r.at("i").integer_in(0, 10), 7);
  EXPECT_EQ(error_of([&] { r.at("n").integer_in(0, 10); }), "f.json: n: expected an integer");
  EXPECT_EQ(error_of([&] { r.at("i").integer_in(0, 5); }),
            "f.json: i: expected an integer in [0, 5], got 7");
  EXPECT_TRUE(r.at("t").boolean());
  EXPECT_EQ(error_of([&] { r.at("i").boolean(); }), "f.json: i: expected true or false");
  EXPECT_EQ(r.at("s").string(), "text");
  EXPECT_EQ(error_of([&] { r.at("i").string(); }), "f.json: i: expected a string");
}

// Found while writing tests/fuzz: an integer above LONG_MAX was read as a negative one.
TEST(JsonReader, IntegersAboveLongMaxAreOutOfRangeWithTheirValue) {
  const json d = json::parse(R"({"u": 18446744073709551615, "l": 9223372036854775808})");
  const JsonReader r(d, "f.json");
  EXPECT_EQ(error_of([&] { r.at("u").integer_in(-5, 16); }),
            "f.json: u: expected an integer in [-5, 16], got 18446744073709551615");
  EXPECT_EQ(error_of([&] { r.at("l").integer_in(std::numeric_limits<long>::min(), 0); }),
            "f.json: l: expected an integer in [" +
                std::to_string(std::numeric_limits<long>::min()) + ", 0], got 9223372036854775808");
}

// Found with tests/fuzz (checkpoint): a hash that was not hex threw std::invalid_argument.
TEST(JsonReader, Hex64IsExactlySixteenHexDigits) {
  const json d = json::parse(
      R"({"ok": "84cdf202c4ae1264", "up": "FFFFFFFFFFFFFFFF", "short": "84cd",
          "sign": "-000000000000001", "space": " 84cdf202c4ae126", "long": "84cdf202c4ae12640",
          "word": "zz", "n": 12})");
  const JsonReader r(d, "f.json");
  EXPECT_EQ(r.at("ok").hex64(), 0x84cdf202c4ae1264ull);
  EXPECT_EQ(r.at("up").hex64(), 0xffffffffffffffffull);
  for (const char* bad : {"short", "sign", "space", "long", "word"}) {
    EXPECT_EQ(error_of([&] { r.at(bad).hex64(); }),
              std::string("f.json: ") + bad + ": expected 16 hexadecimal digits");
  }
  EXPECT_EQ(error_of([&] { r.at("n").hex64(); }), "f.json: n: expected a string");
}

TEST(JsonReader, ArraysOfNumbers) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ((r.at("v3").numbers<3>()), (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(error_of([&] { r.at("v3").numbers<4>(); }),
            "f.json: v3: expected an array of 4 numbers, got 3 elements");
  EXPECT_EQ(error_of([&] { r.at("n").numbers<3>(); }),
            "f.json: n: expected an array of 3 numbers, got a number");
  EXPECT_EQ(r.at("v3").number_list(), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(r.at("v3").array_size(), 3u);
  const json holes = json::parse(R"({"v": [1, null, 3]})");
  EXPECT_EQ(error_of([&] { JsonReader(holes, "h.json").at("v").number_list(); }),
            "h.json: v[1]: expected a number, got null");
}

TEST(JsonReader, Vector3InChecksEveryComponentAndNamesIt) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(r.at("v3").vector3_in(1, 3), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(error_of([&] { r.at("v3").vector3_in(0, 2); }),
            "f.json: v3[2]: expected a number in [0, 2], got 3");
  EXPECT_EQ(error_of([&] { r.at("v3").vector3_in(2, 5); }),
            "f.json: v3[0]: expected a number in [2, 5], got 1");
  const json other = json::parse(R"({"two": [0, 0], "huge": [1e308, 0, 0], "hole": [0, null, 0]})");
  const JsonReader o(other, "g.json");
  EXPECT_EQ(error_of([&] { o.at("two").vector3_in(-1, 1); }),
            "g.json: two: expected an array of 3 numbers, got 2 elements");
  EXPECT_EQ(error_of([&] { o.at("huge").vector3_in(-1, 1); }),
            "g.json: huge[0]: expected a number in [-1, 1], got 1e+308");
  EXPECT_EQ(error_of([&] { o.at("hole").vector3_in(-1, 1); }),
            "g.json: hole[1]: expected a number, got null");
}

TEST(JsonReader, FailAtTheTopLevel) {
  const JsonReader r(kDoc, "f.json");
  EXPECT_EQ(error_of([&] { r.fail("expected something"); }),
            "f.json: (top level): expected something");
}

}  // namespace
}  // namespace fg
