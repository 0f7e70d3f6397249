#!/usr/bin/python3
"""How well a cycle library's records predict their own replays (README, "The ball against the
field"; the box's section).

  scripts/replay_spread.py CYCLES_FILE [--json]

A cycles file (policy/formats/cycle_codec.h) keeps each distinct set of poses once, and a library
grown from its own episodes replays recorded poses, so a later record with the same poses as an
earlier one is a replay of it from another start. For every replay whose record and itself both
kept the object, this compares the rotation (rotation vectors, hand frame) and the shift the two
measured, overall and by how far apart their starts lay (object position), and counts replays
that dropped an object their record kept. The search trusts a record's outcome from any start
near it; the spread says how far it may.

Exit status 0, or 2 for a file that is not a cycles file or does not decode.
"""

import argparse
import json
import math
import struct
import sys
import zlib

MAGIC = b"fgcycles"
JOINTS = 20
POSE_NUMBERS = 3 * JOINTS
GRID = 1e-6
DROPPED, CHAINED = 1, 2
# Start distances (m) the spread is broken down by.
BINS = [0, 0.001, 0.002, 0.004, 0.008, math.inf]


def decode(data):
    """The record columns of a cycles file as lists: flags, pose set, position, rotation, shift."""
    if data[:8] != MAGIC or len(data) < 28:
        raise ValueError('expected a cycles file (one that starts "fgcycles")')
    version, records, pose_sets, payload_bytes = struct.unpack("<IIIQ", data[8:28])
    if version not in (1, 2):
        raise ValueError(f"expected cycles file version 1 or 2, got {version}")
    payload = zlib.decompress(data[28:])
    if len(payload) != payload_bytes:
        raise ValueError(f"the payload inflates to {len(payload)} bytes, not {payload_bytes}")
    count = len(payload) // 4
    planes = [payload[b * count:(b + 1) * count] for b in range(4)]
    numbers = [0] * count
    for i in range(count):
        u = planes[0][i] | planes[1][i] << 8 | planes[2][i] << 16 | planes[3][i] << 24
        numbers[i] = u - (1 << 32) if u >= 1 << 31 else u
    at = POSE_NUMBERS * pose_sets

    def take(n):
        nonlocal at
        column = numbers[at:at + n]
        at += n
        return column

    flags = take(records)
    pose = take(records)
    take(JOINTS * records)  # q_end
    vectors = {}
    for name in ("position", "rotation", "shift") + (("orientation",) if version == 2 else ()):
        vectors[name] = [take(records) for _ in range(3)]
    starts = sum(1 for f in flags if not f & CHAINED)
    take(JOINTS * starts)  # q of the records that do not start where the last one ended
    if at != count:
        raise ValueError(f"{count - at} numbers left over after {records} records")
    if any(p < 0 or p >= pose_sets for p in pose):
        raise ValueError("a record names a pose set the file does not have")
    return records, pose_sets, flags, pose, vectors


def quantile(values, q):
    if not values:
        return None
    ordered = sorted(values)
    return ordered[int(q * (len(ordered) - 1))]


def spread(records, pose_sets, flags, pose, vectors):
    def vector(name, n):
        return [vectors[name][k][n] * GRID for k in range(3)]

    def distance(a, b):
        return math.dist(a, b)

    first = {}
    rotation_gap, shift_gap, start_gap = [], [], []
    replays = dropped_where_kept = 0
    for n in range(records):
        if pose[n] not in first:
            first[pose[n]] = n
            continue
        replays += 1
        o = first[pose[n]]
        if flags[o] & DROPPED:
            continue
        if flags[n] & DROPPED:
            dropped_where_kept += 1
            continue
        rotation_gap.append(distance(vector("rotation", o), vector("rotation", n)))
        shift_gap.append(distance(vector("shift", o), vector("shift", n)))
        start_gap.append(distance(vector("position", o), vector("position", n)))
    turned = [math.hypot(*vector("rotation", n)) for n in range(records)
              if not flags[n] & DROPPED]
    by_start = []
    for lo, hi in zip(BINS, BINS[1:]):
        gaps = [g for g, d in zip(rotation_gap, start_gap) if lo <= d < hi]
        by_start.append({"from_m": lo, "to_m": None if math.isinf(hi) else hi,
                         "replays": len(gaps), "median_rad": quantile(gaps, 0.5),
                         "p90_rad": quantile(gaps, 0.9)})
    return {
        "records": records,
        "pose_sets": pose_sets,
        "replays": replays,
        "median_record_rotation_rad": quantile(turned, 0.5),
        "replays_dropped_where_record_kept": dropped_where_kept,
        "rotation_gap_median_rad": quantile(rotation_gap, 0.5),
        "rotation_gap_p90_rad": quantile(rotation_gap, 0.9),
        "shift_gap_median_m": quantile(shift_gap, 0.5),
        "shift_gap_p90_m": quantile(shift_gap, 0.9),
        "by_start_distance": by_start,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cycles", help="a cycles file (<policy>.cycles)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    try:
        with open(args.cycles, "rb") as f:
            result = spread(*decode(f.read()))
    except (OSError, ValueError, zlib.error, struct.error) as e:
        print(f"replay_spread.py: {args.cycles}: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result))
        return 0
    r = result
    print(f"{r['records']} records, {r['pose_sets']} pose sets, {r['replays']} replays; "
          f"a record turns the object a median {r['median_record_rotation_rad']:.3f} rad")
    if r["rotation_gap_median_rad"] is not None:
        print(f"replay against record: rotation a median {r['rotation_gap_median_rad']:.3f} rad "
              f"(p90 {r['rotation_gap_p90_rad']:.3f}), shift {r['shift_gap_median_m'] * 1e3:.1f} mm "
              f"(p90 {r['shift_gap_p90_m'] * 1e3:.1f}); {r['replays_dropped_where_record_kept']} "
              f"replays dropped an object their record kept")
    for b in r["by_start_distance"]:
        if b["replays"]:
            to = "more" if b["to_m"] is None else f"{b['to_m'] * 1e3:.0f} mm"
            print(f"  starts {b['from_m'] * 1e3:.0f} to {to} apart: {b['replays']} replays, "
                  f"median {b['median_rad']:.3f} rad, p90 {b['p90_rad']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
