#!/usr/bin/env python3
"""Writes the seed corpus of the libFuzzer harnesses, tests/fuzz/corpus/<target>/, from the
shipped assets: each reader's shipped file (policies cut to a few states, so they stay small and
keep the assets' hash), files in the format the program writes (checkpoints, action files,
goals) and a few broken variants. Rerun after changing a file format or the assets:
    tests/fuzz/make_corpus.py
"""

import json
import pathlib
import random
import shutil
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASSETS = ROOT / "assets"
OUT = ROOT / "tests" / "fuzz" / "corpus"


def load(rel):
    return json.loads((ASSETS / rel).read_text())


def write(target, name, content):
    d = OUT / target
    d.mkdir(parents=True, exist_ok=True)
    if not isinstance(content, (str, bytes)):
        content = json.dumps(content, indent=1) + "\n"
    if isinstance(content, str):
        content = content.encode()
    (d / name).write_bytes(content)


def variant(doc, edit):
    d = json.loads(json.dumps(doc))
    edit(d)
    return d


def policy_state(q, angle=0.0, rotation=(1.0, 0.0, 0.0, 0.0), position=(0.0, 0.0, 0.0)):
    return {"q": list(q), "angle": angle, "rotation": list(rotation), "position": list(position)}


def cycles_columns(data):
    """The header numbers and the int32 columns of a cycles file (policy/formats/cycle_codec.h)."""
    assert data[:8] == b"fgcycles"
    version, records, pose_sets, payload = struct.unpack_from("<IIIQ", data, 8)
    raw = zlib.decompress(data[28:])
    count = payload // 4
    numbers = [struct.unpack("<i", bytes(raw[b * count + i] for b in range(4)))[0]
               for i in range(count)]
    return version, records, pose_sets, numbers


def cycles_file(pose_columns, record_columns, start_columns):
    """A cycles file from its columns: 60 pose-set columns, 31 per record, 20 of starts."""
    numbers = [v for c in pose_columns + record_columns + start_columns for v in c]
    raw = b"".join(struct.pack("<i", v) for v in numbers)
    planes = b"".join(raw[b::4] for b in range(4))
    header = b"fgcycles" + struct.pack("<IIIQ", 1, len(record_columns[0]), len(pose_columns[0]),
                                       len(raw))
    return header + zlib.compress(planes, 9)


def first_cycles(data, keep):
    """The shipped cycles file cut to its first `keep` records and the pose sets they use."""
    _, records, pose_sets, numbers = cycles_columns(data)
    column = lambda k, n: numbers[k * n:(k + 1) * n]
    poses = [column(c, pose_sets) for c in range(60)]
    rest = numbers[60 * pose_sets:]
    per_record = [rest[c * records:(c + 1) * records] for c in range(31)]
    starts_at = 31 * records
    fresh = [n for n in range(records) if not per_record[0][n] & 2]
    starts = [rest[starts_at + j * len(fresh):starts_at + (j + 1) * len(fresh)]
              for j in range(20)]
    used = sorted(set(per_record[1][:keep]))
    renumber = {p: i for i, p in enumerate(used)}
    kept_poses = [[c[p] for p in used] for c in poses]
    kept = [c[:keep] for c in per_record]
    kept[1] = [renumber[p] for p in kept[1]]
    kept_fresh = [i for i, n in enumerate(fresh) if n < keep]
    kept_starts = [[c[i] for i in kept_fresh] for c in starts]
    return cycles_file(kept_poses, kept, kept_starts)


def main():
    if OUT.exists():
        shutil.rmtree(OUT)
    hand, world, poses = load("hand.json"), load("world.json"), load("poses.json")
    knob, ball = load("tasks/knob.json"), load("tasks/ball.json")
    pose = {p["name"]: p["angles"] for p in poses["poses"]}

    write("hand", "shipped.json", (ASSETS / "hand.json").read_text())
    write("hand", "four_fingers.json", variant(hand, lambda d: d["fingers"].pop()))
    write("hand", "radius_too_big.json",
          variant(hand, lambda d: d["fingers"][0]["segments"][0].update(radius=0.2)))
    write("hand", "limits_swapped.json",
          variant(hand, lambda d: d["fingers"][4]["joints"][0].update(lower=1.0, upper=-1.0)))

    write("world", "shipped.json", (ASSETS / "world.json").read_text())
    write("world", "max_per_pair_float.json",
          variant(world, lambda d: d["contact"].update(max_per_pair=4.5)))
    write("world", "huge_integer.json",
          variant(world, lambda d: d["contact"].update(max_per_pair=18446744073709551615)))
    write("world", "truncated.json", (ASSETS / "world.json").read_text()[:90])

    write("poses", "shipped.json", (ASSETS / "poses.json").read_text())
    write("poses", "two_poses.json", variant(poses, lambda d: d.update(poses=d["poses"][:2])))
    write("poses", "one_pose.json", variant(poses, lambda d: d.update(poses=d["poses"][:1])))
    write("poses", "duplicate_name.json",
          variant(poses, lambda d: d["poses"][1].update(name=d["poses"][0]["name"])))

    write("task", "knob.json", (ASSETS / "tasks" / "knob.json").read_text())
    write("task", "ball.json", (ASSETS / "tasks" / "ball.json").read_text())
    write("task", "ball_required_only.json",
          variant(ball, lambda d: [d.pop(k) for k in ("refine", "aggregate", "perturb")]))
    write("task", "knob_unknown_pose.json",
          variant(knob, lambda d: d["hand"].update(start_pose="nowhere")))
    write("task", "box.json", (ASSETS / "tasks" / "box.json").read_text())
    write("task", "ball_far_default.json",
          variant(ball, lambda d: d["goal"].update(default_quat=[0.0, 1.0, 0.0, 0.0])))

    # Policies: the shipped ones cut to three states (the hash still matches the assets).
    for task in ("knob", "ball"):
        p = load(f"policies/{task}.json")
        p["states"] = p["states"][:3]
        p.pop("cycles", None)  # the cycle library has a harness of its own
        write("policy", f"{task}_3_states.json", json.dumps(p) + "\n")
    knob_policy = load("policies/knob.json")
    knob_policy["states"] = knob_policy["states"][:1]
    write("policy", "knob_format_1.json",
          variant(knob_policy, lambda d: d.update(format="fingergait-policy/1")))
    states = knob_policy["states"]
    ball_policy = load("policies/ball.json")
    ball_policy["states"] = ball_policy["states"][:3]
    ball_policy["cycles"]["file"] = "policy.cycles"  # missing beside the harness's policy.json
    write("policy", "ball_with_cycles.json", json.dumps(ball_policy) + "\n")

    # Cycles files (policy/formats/cycle_codec.h): the shipped one cut to a few records.
    shipped_cycles = (ASSETS / "policies" / "ball.cycles").read_bytes()
    small = first_cycles(shipped_cycles, 12)
    write("cycles", "twelve_records.cycles", small)
    write("cycles", "one_record.cycles", first_cycles(shipped_cycles, 1))
    write("cycles", "truncated.cycles", small[:len(small) // 2])

    # A value-iteration checkpoint as save_training_run writes it: two entries, one curve row.
    bodies = []
    for _ in range(16):  # 15 segments and the object: position, quaternion, velocities
        bodies += [0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    entry = {
        "snapshot": {"bodies": bodies, "targets": pose["relaxed"], "object": [0.5, 0.5]},
        "goal": {"angle": 1.0, "rotation": [1.0, 0.0, 0.0, 0.0], "offset": [0.0, 0.0, 0.0]},
        "feature": policy_state(states[0]["q"], states[0]["angle"]),
        "visited": True,
        "value": -1.5,
        "action": states[0]["action"],
        "covariance": [],
    }
    second = json.loads(json.dumps(entry))
    second["visited"] = False
    second["covariance"] = [1.0 if i % 25 == 0 else 0.0 for i in range(24 * 24)]
    checkpoint = {
        "format": "fingergait-training/2", "task": "knob", "seed": 1, "sweeps": 3,
        "asset_hash": knob_policy["asset_hash"], "sweep": 0, "next": 1, "sweep_size": 2,
        "entries": [entry, second],
        "curve": [[0, 0, 2, -1.5, -1.2, 3.0, 1.0, 0.5, 60, 0.25]],
    }
    write("checkpoint", "two_entries.json", json.dumps(checkpoint) + "\n")
    write("checkpoint", "bad_hash.json", json.dumps(dict(checkpoint, asset_hash="zz")) + "\n")
    write("checkpoint", "next_past_sweep.json", json.dumps(dict(checkpoint, next=5)) + "\n")

    # A dataset-aggregation checkpoint as save_aggregation_run writes it.
    agg_state = dict(policy_state(states[0]["q"], 0.0, (0.92387953, 0.0, 0.0, 0.38268343)))
    agg_state.update(value=-2.0, action=states[0]["action"], doomed=False)
    aggregation = {
        "format": "fingergait-aggregation/2", "task": "ball", "seed": 7,
        "asset_hash": knob_policy["asset_hash"], "rounds": 3, "teacher_rounds": 1,
        "goals_per_round": 40, "goals_per_episode": 1, "round": 0, "next_goal": 1,
        "states": [agg_state, dict(agg_state, doomed=True, value=-10.0)],
        "log": [{"round": 0, "goal": 0, "labels": 6, "reached": True, "dropped": False,
                 "seconds": 12.5}],
    }
    write("aggregation_checkpoint", "two_states.json", json.dumps(aggregation) + "\n")
    write("aggregation_checkpoint", "next_goal_past_round.json",
          json.dumps(dict(aggregation, next_goal=40)) + "\n")
    write("aggregation_checkpoint", "bad_hash.json",
          json.dumps(dict(aggregation, asset_hash="zz")) + "\n")

    # Action files as `optimize --save` writes them.
    for task, names in (("knob", ("dial_grip", "power", "relaxed")),
                        ("ball", ("cup", "spherical", "cup"))):
        action = {"format": "fingergait-action/1", "task": task,
                  "coefficients": [0.1 * (i % 5) for i in range(24)],
                  "poses": [pose[n] for n in names],
                  "provenance": {"goal": 1.0, "seed": 1}}
        write("action", f"{task}.json", action)
    write("action", "two_poses.json",
          variant(action, lambda d: d.update(poses=d["poses"][:2])))

    # Goals files (one JSON goal per line) and goal text.
    write("goals", "knob.jsonl", '{"angle": 1.0}\n{"angle": -2.5}\n\n{"angle": 0}\n')
    write("goals", "ball.jsonl",
          '{"quat": [0.92, 0.38, 0, 0], "pos": [0, 0.005, 0]}\n'
          '{"quat": [1, 0, 0, 0], "pos": [0, 0, 0]}\n')
    write("goals", "box.jsonl", '{"face": 2}\n{"face": 6, "pos": [0.003, 0, 0]}\n')
    write("goals", "goal_text.txt", "0.92,0.38,0,0\n0,0.005,0\n")
    write("goals", "bad_line.jsonl", '{"angle": 1.0}\n{"angle": \n')

    # The structured harness: a task byte, then records of a field index, a kind and 8 bytes.
    rng = random.Random(12)
    write("assets_sim", "knob_unchanged", b"\x00")
    write("assets_sim", "ball_unchanged", b"\x01")
    write("assets_sim", "jar_unchanged", b"\x02")
    write("assets_sim", "box_unchanged", b"\x03")
    for i in range(6):
        data = bytes([i % 2]) + bytes(rng.randrange(256) for _ in range(11 * (1 + i % 3)))
        write("assets_sim", f"random_{i}", data)


if __name__ == "__main__":
    main()
