#!/usr/bin/env python3
"""Greedy finger-gaiting experiment on the ball: for N goals drawn from the eval range (fixed
seed), optimise C cycles in a row (`fingergait optimize --chain C`) on a copy of the assets with
some task fields changed, and print the per-cycle errors and a success/drop summary.

  scripts/chain_experiment.py NAME [section.field=JSON ...]   (env: N goals, C cycles, FG binary)
  e.g. N=14 C=5 scripts/chain_experiment.py rigid object.rolling_resistance=0

Each cycle is printed as rotation_error/position_error_cm, D = dropped. An experiment tool for
asset design, not a test: it takes ~1 s per cycle on 2 threads.
"""
import json
import math
import os
import random
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    name, edits = sys.argv[1], sys.argv[2:]
    binary = os.environ.get("FG", os.path.join(ROOT, "build/app/fingergait"))
    goals, cycles = int(os.environ.get("N", "10")), int(os.environ.get("C", "5"))
    assets = os.path.join("/tmp", "fg_chain_" + name)
    shutil.rmtree(assets, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "assets"), assets)
    task_file = os.path.join(assets, "tasks", "ball.json")
    task = json.load(open(task_file))
    for edit in edits:
        path, value = edit.split("=", 1)
        keys = path.split(".")
        node = task
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = json.loads(value)
    json.dump(task, open(task_file, "w"), indent=2)

    rng = random.Random(7)
    last = []
    for i in range(goals):
        axis = [rng.gauss(0, 1) for _ in range(3)]
        norm = math.sqrt(sum(x * x for x in axis)) or 1.0
        angle = rng.uniform(0, task["goal"]["max_rotation"])
        s = math.sin(angle / 2)
        quat = [math.cos(angle / 2)] + [s * x / norm for x in axis]
        r = task["goal"]["max_offset"]
        while True:
            pos = [rng.uniform(-r, r) for _ in range(3)]
            if sum(x * x for x in pos) <= r * r:
                break
        out = subprocess.run(
            [binary, "optimize", "--task", "ball", "--assets", assets, "--json", "--threads", "2",
             "--chain", str(cycles), "--goal-quat", ",".join("%.9f" % x for x in quat),
             "--goal-pos", ",".join("%.9f" % x for x in pos)],
            capture_output=True, text=True)
        if out.returncode:
            sys.exit(out.stderr.strip())
        result = json.loads(out.stdout)
        chain = result.get("chain", [result["progress"]])
        last.append(chain[-1])
        print(i, "angle %.2f" % angle,
              " ".join("%.2f/%.1f%s" % (c["orientation_error_after"], 100 * c["position_error_after"],
                                         "D" if c["dropped"] else "") for c in chain),
              "hold" if result["holding_at_goal"] else "", flush=True)
    ev = task["eval"]
    success = sum(1 for c in last if not c["dropped"]
                  and c["orientation_error_after"] <= ev["success_rotation"]
                  and c["position_error_after"] <= ev["success_position"])
    drops = sum(1 for c in last if c["dropped"])
    mean = sum(c["orientation_error_after"] for c in last) / len(last)
    print("%s: success %d / %d, drops %d, mean final rotation error %.2f" % (name, success, goals, drops, mean))


if __name__ == "__main__":
    main()
