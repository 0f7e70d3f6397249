// The ball's goal sampler against the Haar measure and the palm plane, and its goal checks.

#include "engine/tasks/ball.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/asset_error.h"
#include "engine/json_reader.h"
#include "engine/task_config.h"

namespace fg {
namespace {

const std::string kAssets = FG_ASSETS_DIR;

// The shipped ball task with `edit` applied, loaded from a temporary copy.
BallTask ball_with(const std::function<void(nlohmann::json&)>& edit) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fg_ball_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  nlohmann::json doc = JsonReader::parse_file(kAssets + "/tasks/ball.json");
  edit(doc);
  const std::string file = (dir / "ball.json").string();
  std::ofstream(file) << doc.dump();
  try {
    BallTask task(load_task_config(file));
    std::filesystem::remove_all(dir);
    return task;
  } catch (...) {
    std::filesystem::remove_all(dir);
    throw;
  }
}

// Kolmogorov-Smirnov distance between the samples and a CDF.
double ks_distance(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  double d = 0;
  const double n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, std::abs(f - i / n), std::abs((i + 1) / n - f)});
  }
  return d;
}

// 1.63 / sqrt(n) is the Kolmogorov-Smirnov critical value at 1 %; the seed is fixed, so a
// sampler that passes always passes.
double ks_bound(size_t n) { return 1.63 / std::sqrt(static_cast<double>(n)); }

constexpr int kSamples = 20000;

std::vector<Goal> sample(const BallTask& t, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Goal> goals;
  for (int i = 0; i < n; ++i) goals.push_back(t.sample_goal(rng));
  return goals;
}

double angle_of(const Goal& g) {
  return rotation_angle_between(Eigen::Quaterniond::Identity(), g.rotation);
}

TEST(BallGoals, ShippedRangeIsTheWholeSphere) {
  EXPECT_DOUBLE_EQ(ball_with([](nlohmann::json&) {}).settings().goal.max_rotation, M_PI);
}

// Haar measure on SO(3): the angle has density (1 - cos t) / pi, CDF (t - sin t) / pi.
TEST(BallGoals, RotationAnglesFollowTheHaarDensity) {
  const BallTask t = ball_with([](nlohmann::json& d) { d["goal"]["max_rotation"] = M_PI; });
  std::vector<double> angles;
  for (const Goal& g : sample(t, kSamples, 11)) angles.push_back(angle_of(g));
  EXPECT_LT(ks_distance(angles, [](double a) { return (a - std::sin(a)) / M_PI; }),
            ks_bound(angles.size()));
  // The angle uniform in [0, pi] (the sampler before) is far from it.
  std::vector<double> uniform;
  std::mt19937_64 rng(11);
  for (int i = 0; i < kSamples; ++i) uniform.push_back(M_PI * uniform01(rng));
  EXPECT_GT(ks_distance(uniform, [](double a) { return (a - std::sin(a)) / M_PI; }), 0.1);
  // Half of all rotations are beyond 132.3 degrees (2.3099 rad, the root of (t - sin t) / pi =
  // 1/2).
  const double beyond =
      std::count_if(angles.begin(), angles.end(), [](double a) { return a > 2.3099; }) /
      static_cast<double>(angles.size());
  EXPECT_NEAR(beyond, 0.5, 0.02);
}

// Uniform over SO(3), so the rotation's axis is uniform on the sphere: each axis component is
// uniform in [-1, 1].
TEST(BallGoals, RotationAxesAreUniform) {
  const BallTask t = ball_with([](nlohmann::json& d) { d["goal"]["max_rotation"] = M_PI; });
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c;
    for (const Goal& g : sample(t, kSamples, 12)) {
      const Eigen::AngleAxisd a(g.rotation);
      c.push_back(a.axis()[k]);
    }
    EXPECT_LT(ks_distance(c, [](double x) { return (x + 1) / 2; }), ks_bound(c.size()));
  }
}

// A smaller range is the Haar measure restricted to it.
TEST(BallGoals, ARestrictedRangeIsTheRestrictedHaarDensity) {
  const double max = 1.0;
  const BallTask t = ball_with([max](nlohmann::json& d) { d["goal"]["max_rotation"] = max; });
  std::vector<double> angles;
  for (const Goal& g : sample(t, kSamples, 13)) {
    angles.push_back(angle_of(g));
    EXPECT_LE(angles.back(), max + 1e-12);
  }
  const double total = max - std::sin(max);
  EXPECT_LT(ks_distance(angles, [total](double a) { return (a - std::sin(a)) / total; }),
            ks_bound(angles.size()));
}

// Offsets are uniform in the disc of radius max_offset in the palm plane: radius CDF (r / R)^2.
TEST(BallGoals, OffsetsLieUniformlyInThePalmPlane) {
  const BallTask t = ball_with([](nlohmann::json& d) {
    d["goal"]["palm_normal"] = {0.0, 0.6, 0.8};
  });
  const PoseGoalSpec& range = t.settings().goal;
  const Eigen::Vector3d n(0, 0.6, 0.8);
  EXPECT_NEAR((range.palm_normal - n).norm(), 0, 1e-15);
  std::vector<double> radii;
  for (const Goal& g : sample(t, kSamples, 14)) {
    EXPECT_NEAR(n.dot(g.offset), 0, 1e-15);
    radii.push_back(g.offset.norm());
    EXPECT_LE(radii.back(), range.max_offset + 1e-15);
    EXPECT_NO_THROW(t.check_goal(g));
  }
  const double r = range.max_offset;
  EXPECT_LT(ks_distance(radii, [r](double x) { return x * x / (r * r); }), ks_bound(radii.size()));
}

TEST(BallGoals, ARotationBeyondARestrictedRangeIsRefused) {
  const BallTask t = ball_with([](nlohmann::json& d) { d["goal"]["max_rotation"] = 1.0; });
  Goal g;
  g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(1.01, Eigen::Vector3d::UnitX()));
  EXPECT_THROW(t.check_goal(g), std::invalid_argument);
  g.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.99, Eigen::Vector3d::UnitX()));
  EXPECT_NO_THROW(t.check_goal(g));
}

TEST(BallGoals, AnOffsetOffThePalmPlaneIsRefusedNamingThePlane) {
  const BallTask t = ball_with([](nlohmann::json& d) { d["goal"]["palm_normal"] = {0, 0, 1}; });
  Goal g;
  g.offset = Eigen::Vector3d(0.004, -0.003, 0);
  EXPECT_NO_THROW(t.check_goal(g));
  g.offset.z() = 0.002;
  try {
    t.check_goal(g);
    ADD_FAILURE() << "an offset 2 mm off the palm plane was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2 mm off the palm plane"), std::string::npos) << what;
    EXPECT_NE(what.find("goal.palm_normal"), std::string::npos) << what;
  }
}

TEST(BallGoals, APalmNormalOfZeroLengthIsABadAsset) {
  try {
    ball_with([](nlohmann::json& d) { d["goal"]["palm_normal"] = {0, 0, 0}; });
    ADD_FAILURE() << "a zero palm normal loaded";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("goal.palm_normal: expected a non-zero direction"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fg
