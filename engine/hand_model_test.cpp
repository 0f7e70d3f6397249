// The hand loader (assets/hand.json), its validation messages, joint limits and clamping.

#include "engine/hand_model.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/asset_error.h"
#include "engine/hand_kinematics.h"
#include "engine/json_reader.h"
#include "engine/pose_library.h"

namespace fg {
namespace {

using nlohmann::json;

const std::string kAssets = FG_ASSETS_DIR;
const std::string kHandFile = kAssets + "/hand.json";

class HandModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fg_hand_model_test_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "hand.json").string();
    shipped_ = JsonReader::parse_file(kHandFile);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The AssetError message of loading the shipped hand after `edit` ("" when it loads).
  std::string load_error(const std::function<void(json&)>& edit) {
    json doc = shipped_;
    edit(doc);
    return load_error_of_text(doc.dump(1));
  }
  std::string load_error_of_text(const std::string& text) {
    std::ofstream(file_) << text;
    try {
      load_hand_model(file_);
    } catch (const AssetError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
  std::string file_;
  json shipped_;
};

TEST(HandModel, LoadsTheShippedHand) {
  const HandModel h = load_hand_model(kHandFile);
  EXPECT_EQ(h.source_file, kHandFile);
  for (int f = 0; f < kNumFingers; ++f) {
    EXPECT_EQ(h.fingers[f].name, kFingerNames[f]);
    for (int s = 0; s < kSegmentsPerFinger; ++s) {
      EXPECT_GT(h.fingers[f].segments[s].mass, 0);
      EXPECT_LT(2 * h.fingers[f].segments[s].radius, h.fingers[f].segments[s].length);
    }
  }
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(h.joint(i).name, joint_name(i));
    EXPECT_LT(h.joint(i).lower, h.joint(i).upper);
    EXPECT_GT(h.joint(i).stiffness, 0);
    EXPECT_GT(h.joint(i).damping, 0);
  }
  // Spot checks against the file: the middle finger's PIP and the thumb's base.
  EXPECT_DOUBLE_EQ(h.fingers[1].segments[0].length, 0.048);
  EXPECT_DOUBLE_EQ(h.joint(6).upper, 1.9);
  EXPECT_DOUBLE_EQ(h.joint(16).stiffness, 0.6);
  EXPECT_NEAR(h.fingers[kThumb].base_ypr[0], 55 * M_PI / 180, 1e-15);
}

TEST(HandModel, JointNamesAndOrder) {
  EXPECT_EQ(joint_name(0), "index_mcp_flex");
  EXPECT_EQ(joint_name(1), "index_mcp_abd");
  EXPECT_EQ(joint_name(6), "middle_pip");
  EXPECT_EQ(joint_name(15), "little_dip");
  EXPECT_EQ(joint_name(16), "thumb_cmc_flex");
  EXPECT_EQ(joint_name(19), "thumb_ip");
}

TEST(HandModel, LimitsStiffnessDampingVectors) {
  const HandModel h = load_hand_model(kHandFile);
  const JointVector lo = h.lower_limits(), hi = h.upper_limits();
  const JointVector kp = h.stiffness(), kd = h.damping();
  for (int i = 0; i < kNumJoints; ++i) {
    const JointSpec& j = h.fingers[i / 4].joints[i % 4];
    EXPECT_EQ(lo[i], j.lower);
    EXPECT_EQ(hi[i], j.upper);
    EXPECT_EQ(kp[i], j.stiffness);
    EXPECT_EQ(kd[i], j.damping);
    // The stops carry the controller and must stay inside (-pi, pi).
    EXPECT_GT(lo[i], -M_PI);
    EXPECT_LT(hi[i], M_PI);
  }
}

TEST(HandModel, ClampKeepsInsideValuesAndClipsOutsideOnes) {
  const HandModel h = load_hand_model(kHandFile);
  const JointVector lo = h.lower_limits(), hi = h.upper_limits();
  const JointVector mid = (lo + hi) / 2;
  EXPECT_EQ(h.clamp(mid), mid);
  EXPECT_EQ(h.clamp(lo), lo);
  EXPECT_EQ(h.clamp(hi), hi);
  EXPECT_EQ(h.clamp(hi + JointVector::Constant(1.0)), hi);
  EXPECT_EQ(h.clamp(lo - JointVector::Constant(1.0)), lo);
  JointVector mixed = mid;
  mixed[3] = 10;
  mixed[17] = -10;
  JointVector expected = mid;
  expected[3] = hi[3];
  expected[17] = lo[17];
  EXPECT_EQ(h.clamp(mixed), expected);
}

TEST(HandModel, ShippedPosesLieInsideTheLimits) {
  const HandModel h = load_hand_model(kHandFile);
  const PoseLibrary lib = load_pose_library(kAssets + "/poses.json", h);
  ASSERT_GE(lib.poses.size(), 10u);
  for (const auto& [name, q] : lib.poses) {
    SCOPED_TRACE(name);
    EXPECT_EQ(h.clamp(q), q);
  }
}

TEST(HandKinematics, FlexionMovesFingertipsPalmward) {
  // Hand frame +z is the palmar side; positive flexion of any flexion joint moves the tip to +z.
  const HandModel h = load_hand_model(kHandFile);
  for (int f = 0; f < kNumFingers; ++f) {
    for (int j : {0, 2, 3}) {
      SCOPED_TRACE(joint_name(f * 4 + j));
      JointVector q = JointVector::Zero();
      const Eigen::Vector3d straight = fingertip(h, f, q);
      q[f * 4 + j] = 0.3;
      const Eigen::Vector3d bent = fingertip(h, f, q);
      // Relative to the finger's base frame, whose z is the palmar side of that finger.
      const Eigen::Matrix3d base = finger_base_rotation(h.fingers[f]);
      EXPECT_GT((base.transpose() * (bent - straight)).z(), 1e-3);
    }
  }
  // For the four fingers the base frame is the hand frame up to yaw: +z of the hand itself.
  JointVector q = JointVector::Zero();
  q[0] = q[2] = q[3] = 0.5;
  EXPECT_GT(fingertip(h, 0, q).z(), fingertip(h, 0, JointVector::Zero()).z() + 0.03);
}

TEST(HandKinematics, StraightFingerTipIsBasePlusSegmentLengths) {
  const HandModel h = load_hand_model(kHandFile);
  const FingerSpec& middle = h.fingers[1];
  const double length =
      middle.segments[0].length + middle.segments[1].length + middle.segments[2].length;
  EXPECT_TRUE(fingertip(h, 1, JointVector::Zero())
                  .isApprox(middle.base_position + Eigen::Vector3d(length, 0, 0), 1e-12));
}

TEST_F(HandModelTest, TheUneditedCopyLoads) {
  EXPECT_EQ(load_error([](json&) {}), "");
}

TEST_F(HandModelTest, ThreeJointsInAFinger) {
  const std::string e = load_error([](json& d) { d["fingers"][1]["joints"].erase(3); });
  EXPECT_EQ(e, file_ + ": fingers[1].joints: expected 4 joints, got 3");
}

TEST_F(HandModelTest, NegativeMass) {
  const std::string e = load_error([](json& d) { d["fingers"][0]["segments"][1]["mass"] = -0.01; });
  EXPECT_EQ(e,
            file_ + ": fingers[0].segments[1].mass: expected a number in [0.0001, 1], got -0.01");
}

TEST_F(HandModelTest, MissingField) {
  const std::string e = load_error([](json& d) { d["fingers"][4]["joints"][2].erase("damping"); });
  EXPECT_EQ(e, file_ + ": fingers[4].joints[2].damping: missing required field");
}

TEST_F(HandModelTest, NanAsStringOrNull) {
  EXPECT_EQ(load_error([](json& d) { d["fingers"][2]["joints"][0]["stiffness"] = "NaN"; }),
            file_ + ": fingers[2].joints[0].stiffness: expected a number, got string");
  EXPECT_EQ(load_error([](json& d) { d["palm"]["half_extents"][1] = nullptr; }),
            file_ + ": palm.half_extents[1]: expected a number, got null");
}

TEST_F(HandModelTest, LiteralNanIsASyntaxError) {
  std::string text = shipped_.dump(1);
  const std::string key = "\"friction\": 1.0";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "\"friction\": NaN");
  const std::string e = load_error_of_text(text);
  EXPECT_EQ(e.rfind(file_ + ": invalid JSON: ", 0), 0u) << e;
}

TEST_F(HandModelTest, TruncatedFile) {
  const std::string text = shipped_.dump(1);
  const std::string e = load_error_of_text(text.substr(0, text.size() / 2));
  EXPECT_EQ(e.rfind(file_ + ": invalid JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("line"), std::string::npos) << e;
}

TEST_F(HandModelTest, LimitsOutsideTheStopRangeOrReversed) {
  EXPECT_EQ(load_error([](json& d) { d["fingers"][0]["joints"][2]["upper"] = 3.5; }),
            file_ + ": fingers[0].joints[2].upper: expected a number in [-3.1, 3.1], got 3.5");
  EXPECT_EQ(load_error([](json& d) { d["fingers"][0]["joints"][2]["upper"] = -0.1; }),
            file_ + ": fingers[0].joints[2].upper: expected upper > lower");
}

TEST_F(HandModelTest, OrderAndNamesAreFixed) {
  EXPECT_EQ(load_error([](json& d) { std::swap(d["fingers"][0], d["fingers"][1]); }),
            file_ + ": fingers[0].name: expected \"index\" (finger order is fixed)");
  EXPECT_EQ(
      load_error([](json& d) { d["fingers"][3]["joints"][1]["name"] = "little_pip"; }),
      file_ + ": fingers[3].joints[1].name: expected \"little_mcp_abd\" (joint order is fixed)");
  EXPECT_EQ(load_error([](json& d) { d["fingers"].erase(4); }),
            file_ + ": fingers: expected 5 fingers (index, middle, ring, little, thumb), got 4");
}

TEST_F(HandModelTest, GeometryChecks) {
  EXPECT_EQ(load_error([](json& d) { d["fingers"][1]["segments"][2]["radius"] = 0.011; }),
            file_ + ": fingers[1].segments[2].radius: expected radius < length / 2");
  EXPECT_EQ(load_error([](json& d) { d["palm"]["half_extents"][2] = 0; }),
            file_ + ": palm.half_extents[2]: expected a number in [0.005, 0.2], got 0");
  EXPECT_EQ(load_error([](json& d) { d["fingers"][0]["segments"].erase(0); }),
            file_ + ": fingers[0].segments: expected 3 segments, got 2");
  EXPECT_EQ(load_error([](json& d) { d["format"] = "fingergait-hand/2"; }),
            file_ + ": format: expected \"fingergait-hand/1\"");
}

TEST_F(HandModelTest, MessagesAreOneLine) {
  for (const std::string& e : {load_error([](json& d) { d["fingers"][1]["joints"].erase(3); }),
                               load_error_of_text("{\"format\": ")}) {
    EXPECT_FALSE(e.empty());
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace fg
