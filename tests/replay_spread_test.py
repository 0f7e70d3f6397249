#!/usr/bin/python3
"""scripts/replay_spread.py on the shipped ball library: it reads the whole cycles file (no
number left over, every pose set named), finds the records the policy file says it has, counts
every record after the first of its pose set as a replay, and names the file when it is not a
cycles file or is cut short.

  tests/replay_spread_test.py SOURCE_DIR   (registered with ctest)
"""
import json
import os
import subprocess
import sys
import tempfile


def run(script, path):
    return subprocess.run([sys.executable, script, path, "--json"], capture_output=True, text=True)


def main():
    source = sys.argv[1]
    script = os.path.join(source, "scripts", "replay_spread.py")
    policy = os.path.join(source, "assets", "policies", "ball.json")
    cycles = os.path.join(source, "assets", "policies", "ball.cycles")
    with open(policy) as f:
        expected = json.load(f)["cycles"]["records"]
    done = run(script, cycles)
    assert done.returncode == 0, done.stderr
    r = json.loads(done.stdout)
    assert r["records"] == expected, (r["records"], expected)
    assert 0 < r["pose_sets"] <= r["records"]
    assert r["replays"] == r["records"] - r["pose_sets"], r
    compared = sum(b["replays"] for b in r["by_start_distance"])
    assert 0 < compared and compared + r["replays_dropped_where_record_kept"] <= r["replays"], r
    assert r["rotation_gap_median_rad"] <= r["rotation_gap_p90_rad"]
    with tempfile.TemporaryDirectory() as d:
        cut = os.path.join(d, "cut.cycles")
        with open(cycles, "rb") as f, open(cut, "wb") as g:
            g.write(f.read(4096))
        for bad in (cut, policy):
            done = run(script, bad)
            assert done.returncode == 2, (bad, done.returncode)
            assert bad in done.stderr and done.stdout == "", done.stderr
    print("replay_spread_test: ok")


if __name__ == "__main__":
    main()
