#pragma once
// The binary cycles file beside a policy with a cycle library (`<policy>.cycles`, named by the
// policy file's "cycles" section). A library holds tens of thousands of records of ~100 numbers
// each; as JSON that is 20 MB, this format keeps it near 3 MB without losing a bit.
//
// Layout, little-endian:
//   "fgcycles" | u32 version (1 or 2) | u32 records | u32 pose sets | u64 payload bytes | zlib
//   stream
// The zlib stream inflates to the payload: int32 numbers on the records' 1e-6 grid (rad, m),
// stored column by column, then byte plane by byte plane (every number's low byte first), so
// that deflate sees long runs of similar bytes. The columns, in order:
//   each distinct pose set's 60 joint angles (3 poses x 20 joints), one column per angle;
//   per record: flags (bit 0 dropped, bit 1 `q` is the previous record's `q_end`), the index of
//   its pose set, q_end (20), position (3), rotation (3), shift (3), and in version 2 the start
//   orientation (3, a rotation vector; version 1 is written when every record's is zero);
//   q (20) of the records whose flags do not say it is the previous record's q_end.

#include <string>
#include <vector>

#include "policy/acting/cycle_library.h"

namespace fg {

/// The records as the bytes of a cycles file (their numbers are on the 1e-6 grid already).
std::string encode_cycle_records(const std::vector<CycleRecord>& records);

/// The records of a cycles file's bytes, all or nothing; throws AssetError naming `file` and
/// what is wrong (bad header, corrupt stream, a number out of range, a bad pose index).
std::vector<CycleRecord> decode_cycle_records(const std::string& bytes, const std::string& file);

}  // namespace fg
