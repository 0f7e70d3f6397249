// The cycles file (policy/formats/cycle_codec.cpp): records read back exactly, whether or not they
// start where the record before ended; a bad or corrupt file is refused with a line naming it.
#include "policy/formats/cycle_codec.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/asset_error.h"

namespace fg {
namespace {

// Records as an episode makes them (each starts where the last ended) with some that start
// anew, two pose sets, one drop; numbers on the grid, as CycleLibrary::add keeps them.
std::vector<CycleRecord> some_records(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  GaitPoses shared;
  for (JointVector& p : shared.pose)
    for (int j = 0; j < kNumJoints; ++j) p[j] = u(rng);
  CycleLibrary library;
  for (int n = 0; n < count; ++n) {
    CycleRecord r;
    for (int j = 0; j < kNumJoints; ++j) r.q[j] = u(rng), r.q_end[j] = u(rng);
    if (n > 0 && n % 3 != 0) r.q = library.records().back().q_end;
    r.position = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.01;
    r.rotation = Eigen::Vector3d(u(rng), u(rng), u(rng));
    r.shift = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.01;
    r.dropped = n == 3;
    r.poses = shared;
    if (n == 4) r.poses.pose[1][7] += 0.5;
    library.add(r);
  }
  return library.records();
}

std::string error_of(const std::string& bytes) {
  try {
    decode_cycle_records(bytes, "p.cycles");
  } catch (const AssetError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CycleCodec, RecordsReadBackExactly) {
  const std::vector<CycleRecord> records = some_records(40, 5);
  const std::vector<CycleRecord> back = decode_cycle_records(encode_cycle_records(records), "p");
  ASSERT_EQ(back.size(), records.size());
  for (size_t i = 0; i < records.size(); ++i) EXPECT_TRUE(back[i] == records[i]) << "record " << i;
  // A number is kept on the micro grid.
  EXPECT_EQ(records[0].q[0], std::round(records[0].q[0] * kCycleGrid) / kCycleGrid);
}

// Records that keep a start orientation (the box's) are written as version 2 and read back
// exactly; records that all start at the identity (the ball's) stay version 1.
TEST(CycleCodec, StartOrientationsMakeVersionTwo) {
  const std::vector<CycleRecord> plain = some_records(12, 6);
  EXPECT_EQ(encode_cycle_records(plain)[8], 1);
  CycleLibrary library;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (CycleRecord r : plain) {
    r.orientation = Eigen::Vector3d(u(rng), u(rng), u(rng));
    library.add(r);
  }
  const std::string bytes = encode_cycle_records(library.records());
  EXPECT_EQ(bytes[8], 2);
  const std::vector<CycleRecord> back = decode_cycle_records(bytes, "p");
  ASSERT_EQ(back.size(), plain.size());
  for (size_t i = 0; i < back.size(); ++i) {
    EXPECT_TRUE(back[i] == library.records()[i]) << "record " << i;
    EXPECT_NE(back[i].orientation, Eigen::Vector3d::Zero());
  }
  // The same payload called version 1 is three columns a record too long.
  std::string as_one = bytes;
  as_one[8] = 1;
  EXPECT_NE(error_of(as_one).find("does not fit"), std::string::npos);
}

TEST(CycleCodec, AnEmptyLibraryReadsBackEmpty) {
  EXPECT_TRUE(decode_cycle_records(encode_cycle_records({}), "p").empty());
}

TEST(CycleCodec, ChainedStartsAndSharedPosesAreNotStoredTwice) {
  std::vector<CycleRecord> chained = some_records(300, 7);
  std::vector<CycleRecord> apart = chained;
  // The same records with every start apart from the last end and every pose set its own.
  for (size_t n = 0; n < apart.size(); ++n) {
    apart[n].q[0] += 1e-6;
    apart[n].poses.pose[0][0] = static_cast<double>(n) / kCycleGrid;
  }
  // Two thirds of the records start where the one before ended: 20 of their 51 numbers go.
  EXPECT_LT(encode_cycle_records(chained).size() * 5 / 4, encode_cycle_records(apart).size());
}

TEST(CycleCodec, ABadHeaderIsNamed) {
  const std::string good = encode_cycle_records(some_records(10, 3));
  EXPECT_NE(error_of("").find("p.cycles: expected a cycles file"), std::string::npos);
  EXPECT_NE(error_of("{\"format\": 1}").find("expected a cycles file"), std::string::npos);
  std::string version = good;
  version[8] = 3;
  EXPECT_NE(error_of(version).find("expected cycles file version 1 or 2, got 3"),
            std::string::npos);
  std::string more_poses = good;
  more_poses[16] = 50;  // 50 pose sets for 10 records
  EXPECT_NE(error_of(more_poses).find("50 pose sets for 10 records"), std::string::npos);
  std::string huge = good;
  huge[27] = 0x40;  // a payload of 2^62 bytes
  EXPECT_NE(error_of(huge).find("does not fit"), std::string::npos) << error_of(huge);
}

TEST(CycleCodec, ACorruptStreamIsNamed) {
  const std::string good = encode_cycle_records(some_records(10, 3));
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x5a;
  EXPECT_NE(error_of(flipped).find("p.cycles: corrupt compressed records"), std::string::npos)
      << error_of(flipped);
  EXPECT_NE(error_of(good.substr(0, good.size() - 3)).find("corrupt"), std::string::npos);
  EXPECT_NE(error_of(good + "x").find("corrupt"), std::string::npos);
}

TEST(CycleCodec, NumbersOutOfRangeAreNamed) {
  std::vector<CycleRecord> records = some_records(6, 9);
  records[4].q_end[3] = 12.5;
  EXPECT_NE(error_of(encode_cycle_records(records)).find("record 4 q_end[3]: 12.5"),
            std::string::npos)
      << error_of(encode_cycle_records(records));
  records = some_records(6, 9);
  records[2].rotation = Eigen::Vector3d(2.5, 2.5, 0);
  EXPECT_NE(error_of(encode_cycle_records(records)).find("record 2: expected a rotation vector"),
            std::string::npos);
  records = some_records(6, 9);
  records[0].poses.pose[2][1] = -11;
  EXPECT_NE(error_of(encode_cycle_records(records)).find("pose set 0 number 41"), std::string::npos)
      << error_of(encode_cycle_records(records));
  records = some_records(6, 9);
  records[5].shift.z() = 2;
  EXPECT_NE(error_of(encode_cycle_records(records)).find("record 5 shift[2]: 2.0"),
            std::string::npos);
}

}  // namespace
}  // namespace fg
