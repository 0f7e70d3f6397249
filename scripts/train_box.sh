#!/bin/sh
# The box policy's recipe (issue 27; README, "Shipped policies"): a k-NN base learned by value
# iteration and aggregation on goals up to 90 degrees (the ball's curriculum: a whole-sphere
# base from nothing did far worse on the ball), then the cycle library grown on it for the whole
# sphere. Deterministic for its seeds and resumable: run the script again after a stop and it
# continues from the last finished step's output and the running step's checkpoint.
#
#   scripts/train_box.sh [WORK_DIR] [THREADS]  # then: cp WORK_DIR/box.json WORK_DIR/box.cycles assets/policies/
#
# FINGERGAIT (the binary, default build/app/fingergait) and ASSETS (an assets folder, default
# the shipped one) may be set in the environment.
set -eu

fingergait=${FINGERGAIT:-build/app/fingergait}
work=${1:-runs/box}
threads=${2:-2}
assets=${ASSETS:-assets}
mkdir -p "$work"

# The base's goals: the shipped task with goal.max_rotation at 90 degrees (a field a policy's
# hash leaves out, so the base loads with the shipped task too).
if [ ! -f "$work/assets_base/tasks/box.json" ]; then
  rm -rf "$work/assets_base.tmp"
  cp -r "$assets" "$work/assets_base.tmp"
  python3 - "$work/assets_base.tmp/tasks/box.json" <<'PY'
import json, math, sys
path = sys.argv[1]
with open(path) as f:
    task = json.load(f)
task["goal"]["max_rotation"] = math.pi / 2
with open(path, "w") as f:
    json.dump(task, f, indent=2)
PY
  rm -rf "$work/assets_base"
  mv "$work/assets_base.tmp" "$work/assets_base"
fi

step() {
  out=$1
  step_assets=$2
  shift 2
  if [ -f "$work/$out.done" ]; then return; fi
  "$fingergait" train --task box --out "$work/$out.json" --threads "$threads" --resume \
    --assets "$step_assets" "$@"
  touch "$work/$out.done"
}

base="$work/assets_base"
step box_vi "$base" --seed 1
step box_dagger1 "$base" --aggregate "$work/box_vi.json" --seed 7
# The library on the base for the whole sphere (the shipped task's "library" section).
step box "$assets" --library "$work/box_dagger1.json" --seed 1
echo "box policy: $work/box.json (with box.cycles); ship it with: cp $work/box.json $work/box.cycles assets/policies/"
