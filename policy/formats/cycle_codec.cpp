#include "policy/formats/cycle_codec.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "engine/asset_error.h"

namespace fg {

namespace {

constexpr char kMagic[] = "fgcycles";
constexpr size_t kMagicBytes = 8;
// Version 2 adds each record's start orientation; a library whose records all start at the
// identity (the ball's) is written as version 1, byte for byte as before.
constexpr uint32_t kVersion = 1, kOrientedVersion = 2;
constexpr size_t kHeaderBytes = kMagicBytes + 4 + 4 + 4 + 8;
constexpr int kPoseNumbers = 3 * kNumJoints;
// Per record, q aside: flags, pose index, q_end, position, rotation, shift (and in version 2
// the start orientation).
constexpr int kRecordColumns = 2 + kNumJoints + 3 * 3;
constexpr int kOrientedRecordColumns = kRecordColumns + 3;
constexpr uint32_t kDropped = 1, kStartsWhereTheLastEnded = 2;
// Deflate cannot expand more than about 1032 : 1, so a header promising more than this per
// compressed byte is corrupt and refused before the payload is allocated.
constexpr uint64_t kMaxInflation = 1100;
// Joint angles (rad), positions and shifts (m) and rotation vectors within what a hand can do:
// the grid's int32 holds them and distances stay finite.
constexpr double kMaxAngle = 10, kMaxMetres = 1, kMaxRotation = 4;

int32_t to_grid(double x) { return static_cast<int32_t>(std::lround(x * kCycleGrid)); }

void put_le(std::string& out, uint64_t v, int bytes) {
  for (int b = 0; b < bytes; ++b) out.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}

uint64_t get_le(const std::string& in, size_t at, int bytes) {
  uint64_t v = 0;
  for (int b = 0; b < bytes; ++b)
    v |= static_cast<uint64_t>(static_cast<unsigned char>(in[at + b])) << (8 * b);
  return v;
}

// The numbers of the decoded payload in column order, each read once, with range checks that
// name the record and the field.
class ColumnReader {
 public:
  ColumnReader(std::vector<int32_t> numbers, const std::string& file)
      : numbers_(std::move(numbers)), file_(file) {}
  int32_t next() { return numbers_.at(at_++); }
  /// The next number in metres or radians; `field()` names it when it is beyond +-limit.
  template <class Field>
  double next_in(double limit, const Field& field, const char* unit) {
    const double v = next() / kCycleGrid;
    if (std::abs(v) > limit)
      throw AssetError(file_, field(),
                       std::to_string(v) + " " + unit + ", expected within +-" +
                           std::to_string(static_cast<int>(limit)));
    return v;
  }
  size_t remaining() const { return numbers_.size() - at_; }

 private:
  std::vector<int32_t> numbers_;
  size_t at_ = 0;
  const std::string& file_;
};

// Names a record's number for an error, only when there is one.
auto record_field(size_t n, const char* what, int i) {
  return [=] { return "record " + std::to_string(n) + " " + what + "[" + std::to_string(i) + "]"; };
}

}  // namespace

std::string encode_cycle_records(const std::vector<CycleRecord>& records) {
  // Libraries grown from their own episodes run the same poses many times: each set once.
  std::map<std::vector<int32_t>, uint32_t> pose_index;
  std::vector<const GaitPoses*> pose_sets;
  std::vector<uint32_t> pose_of(records.size());
  for (size_t n = 0; n < records.size(); ++n) {
    std::vector<int32_t> key;
    key.reserve(kPoseNumbers);
    for (const JointVector& pose : records[n].poses.pose)
      for (int j = 0; j < kNumJoints; ++j) key.push_back(to_grid(pose[j]));
    const auto [it, added] = pose_index.emplace(std::move(key), pose_sets.size());
    if (added) pose_sets.push_back(&records[n].poses);
    pose_of[n] = it->second;
  }
  const auto chained = [&records](size_t n) {
    return n > 0 && records[n].q == records[n - 1].q_end;
  };
  const bool oriented = std::any_of(records.begin(), records.end(), [](const CycleRecord& r) {
    return r.orientation != Eigen::Vector3d::Zero();
  });

  std::vector<int32_t> numbers;
  for (int c = 0; c < kPoseNumbers; ++c)
    for (const GaitPoses* p : pose_sets)
      numbers.push_back(to_grid(p->pose[c / kNumJoints][c % kNumJoints]));
  for (size_t n = 0; n < records.size(); ++n)
    numbers.push_back(static_cast<int32_t>((records[n].dropped ? kDropped : 0) |
                                           (chained(n) ? kStartsWhereTheLastEnded : 0)));
  for (size_t n = 0; n < records.size(); ++n) numbers.push_back(static_cast<int32_t>(pose_of[n]));
  for (int j = 0; j < kNumJoints; ++j)
    for (const CycleRecord& r : records) numbers.push_back(to_grid(r.q_end[j]));
  for (const Eigen::Vector3d CycleRecord::*v :
       {&CycleRecord::position, &CycleRecord::rotation, &CycleRecord::shift})
    for (int i = 0; i < 3; ++i)
      for (const CycleRecord& r : records) numbers.push_back(to_grid((r.*v)[i]));
  if (oriented)
    for (int i = 0; i < 3; ++i)
      for (const CycleRecord& r : records) numbers.push_back(to_grid(r.orientation[i]));
  for (int j = 0; j < kNumJoints; ++j)
    for (size_t n = 0; n < records.size(); ++n)
      if (!chained(n)) numbers.push_back(to_grid(records[n].q[j]));

  // Byte planes: the low bytes of every number, then the next, ...
  const size_t count = numbers.size();
  std::string payload(4 * count, '\0');
  for (size_t i = 0; i < count; ++i) {
    const auto u = static_cast<uint32_t>(numbers[i]);
    for (int b = 0; b < 4; ++b) payload[b * count + i] = static_cast<char>((u >> (8 * b)) & 0xff);
  }
  uLongf packed_size = compressBound(payload.size());
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                reinterpret_cast<const Bytef*>(payload.data()), payload.size(),
                Z_BEST_COMPRESSION) != Z_OK)
    throw std::runtime_error("cycles file: zlib could not compress the records");
  packed.resize(packed_size);

  std::string out(kMagic, kMagicBytes);
  put_le(out, oriented ? kOrientedVersion : kVersion, 4);
  put_le(out, records.size(), 4);
  put_le(out, pose_sets.size(), 4);
  put_le(out, payload.size(), 8);
  return out + packed;
}

std::vector<CycleRecord> decode_cycle_records(const std::string& bytes, const std::string& file) {
  const auto fail = [&file](const std::string& what) { throw AssetError(file, "", what); };
  if (bytes.size() < kHeaderBytes || bytes.compare(0, kMagicBytes, kMagic) != 0)
    fail("expected a cycles file (one that starts \"fgcycles\")");
  const uint64_t version = get_le(bytes, kMagicBytes, 4);
  if (version != kVersion && version != kOrientedVersion)
    fail("expected cycles file version " + std::to_string(kVersion) + " or " +
         std::to_string(kOrientedVersion) + ", got " + std::to_string(version));
  const bool oriented = version == kOrientedVersion;
  const uint64_t record_columns = oriented ? kOrientedRecordColumns : kRecordColumns;
  const uint64_t records = get_le(bytes, kMagicBytes + 4, 4);
  const uint64_t pose_sets = get_le(bytes, kMagicBytes + 8, 4);
  const uint64_t payload_bytes = get_le(bytes, kMagicBytes + 12, 8);
  const size_t packed_bytes = bytes.size() - kHeaderBytes;
  if (pose_sets > records || (records > 0 && pose_sets == 0))
    fail(std::to_string(pose_sets) + " pose sets for " + std::to_string(records) +
         " records: expected between 1 and the number of records");
  // Every record has its columns; those that do not start where the one before ended add q.
  const uint64_t least = 4 * (kPoseNumbers * pose_sets + record_columns * records);
  const uint64_t per_start = 4 * kNumJoints;
  if (payload_bytes < least || payload_bytes > least + per_start * records ||
      (payload_bytes - least) % per_start != 0 ||
      payload_bytes > kMaxInflation * packed_bytes + 1024)
    fail("a payload of " + std::to_string(payload_bytes) + " bytes does not fit " +
         std::to_string(records) + " records and " + std::to_string(pose_sets) + " pose sets in " +
         std::to_string(packed_bytes) + " compressed bytes");
  std::string payload(payload_bytes, '\0');
  uLongf inflated = payload_bytes;
  uLong consumed = packed_bytes;
  const int status =
      uncompress2(reinterpret_cast<Bytef*>(payload.data()), &inflated,
                  reinterpret_cast<const Bytef*>(bytes.data() + kHeaderBytes), &consumed);
  if (status != Z_OK || inflated != payload_bytes || consumed != packed_bytes)
    fail("corrupt compressed records (zlib status " + std::to_string(status) + ", " +
         std::to_string(inflated) + " of " + std::to_string(payload_bytes) + " bytes)");

  const size_t count = payload_bytes / 4;
  std::vector<int32_t> numbers(count);
  for (size_t i = 0; i < count; ++i) {
    uint32_t u = 0;
    for (int b = 0; b < 4; ++b)
      u |= static_cast<uint32_t>(static_cast<unsigned char>(payload[b * count + i])) << (8 * b);
    numbers[i] = static_cast<int32_t>(u);
  }
  ColumnReader in(std::move(numbers), file);

  std::vector<GaitPoses> table(pose_sets);
  for (int c = 0; c < kPoseNumbers; ++c)
    for (size_t p = 0; p < table.size(); ++p)
      table[p].pose[c / kNumJoints][c % kNumJoints] = in.next_in(
          kMaxAngle,
          [=] { return "pose set " + std::to_string(p) + " number " + std::to_string(c); }, "rad");
  std::vector<CycleRecord> read(records);
  std::vector<bool> chained(records);
  for (size_t n = 0; n < records; ++n) {
    const int32_t flags = in.next();
    if (flags & ~static_cast<int32_t>(kDropped | kStartsWhereTheLastEnded))
      fail("record " + std::to_string(n) + ": unknown flags " + std::to_string(flags));
    if (n == 0 && (flags & kStartsWhereTheLastEnded))
      fail("record 0: flags say it starts where the record before ended, but it is the first");
    read[n].dropped = flags & kDropped;
    chained[n] = flags & kStartsWhereTheLastEnded;
  }
  for (size_t n = 0; n < records; ++n) {
    const int32_t pose = in.next();
    if (pose < 0 || static_cast<uint64_t>(pose) >= pose_sets)
      fail("record " + std::to_string(n) + ": pose set " + std::to_string(pose) +
           ", expected below " + std::to_string(pose_sets));
    read[n].poses = table[static_cast<size_t>(pose)];
  }
  for (int j = 0; j < kNumJoints; ++j)
    for (size_t n = 0; n < records; ++n)
      read[n].q_end[j] = in.next_in(kMaxAngle, record_field(n, "q_end", j), "rad");
  const std::pair<Eigen::Vector3d CycleRecord::*, const char*> vectors[] = {
      {&CycleRecord::position, "position"},
      {&CycleRecord::rotation, "rotation"},
      {&CycleRecord::shift, "shift"}};
  for (const auto& [v, name] : vectors)
    for (int i = 0; i < 3; ++i)
      for (size_t n = 0; n < records; ++n)
        (read[n].*v)[i] =
            in.next_in(v == &CycleRecord::rotation ? kMaxRotation : kMaxMetres,
                       record_field(n, name, i), v == &CycleRecord::rotation ? "rad" : "m");
  if (oriented)
    for (int i = 0; i < 3; ++i)
      for (size_t n = 0; n < records; ++n)
        read[n].orientation[i] = in.next_in(kMaxRotation, record_field(n, "orientation", i), "rad");
  size_t starts = 0;
  for (size_t n = 0; n < records; ++n) starts += chained[n] ? 0 : 1;
  if (in.remaining() != starts * kNumJoints)
    fail(std::to_string(starts) + " records start anew but the payload holds " +
         std::to_string(in.remaining()) + " numbers for their joints");
  for (int j = 0; j < kNumJoints; ++j)
    for (size_t n = 0; n < records; ++n)
      if (!chained[n]) read[n].q[j] = in.next_in(kMaxAngle, record_field(n, "q", j), "rad");
  for (size_t n = 0; n < records; ++n) {
    if (chained[n]) read[n].q = read[n - 1].q_end;
    if (read[n].rotation.norm() > M_PI + 1e-5 || read[n].orientation.norm() > M_PI + 1e-5)
      fail("record " + std::to_string(n) + ": expected a rotation vector no longer than pi");
  }
  return read;
}

}  // namespace fg
