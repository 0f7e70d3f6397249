#!/bin/sh
# The shipped ball policy's recipe (README, "Shipped policies"): the k-NN base, then the cycle
# library grown on it for the whole sphere at the task's tolerance. Deterministic for its seed and
# resumable: run the script again after a stop and it continues from the last finished step's
# output and the running step's checkpoint. About 15-20 min on 2 cores.
#
#   scripts/train_ball.sh [WORK_DIR] [THREADS]  # then: cp WORK_DIR/ball.json WORK_DIR/ball.cycles assets/policies/
#
# The base is a curriculum: the k-NN (2924 states) that value iteration and five aggregations
# learned on goals up to 90 degrees at 0.35 rad, as shipped until commit d3e4711 (made from
# nothing by scripts/train_ball.sh of commit 5082a82, about 80 min on 2 cores; d3e4711 only
# re-hashed it when the goal range left the hash). Trained on the whole sphere at 0.09 rad
# instead, value iteration and one aggregation gave a base whose library reached 35 % after five
# rounds, against 87 % from this one (README). The base is read from git, so this runs in a clone.
#
# FINGERGAIT (the binary, default build/app/fingergait) and ASSETS (an assets folder, default
# the shipped one) may be set in the environment.
set -eu

fingergait=${FINGERGAIT:-build/app/fingergait}
work=${1:-runs/ball}
threads=${2:-2}
base_commit=d3e4711
mkdir -p "$work"
assets_option=""
if [ -n "${ASSETS:-}" ]; then assets_option="--assets $ASSETS"; fi

# The k-NN base: the states of the ball policy at base_commit without its cycle library.
if [ ! -f "$work/ball_knn.json" ]; then
  git show "$base_commit:assets/policies/ball.json" |
    python3 -c 'import json, sys; d = json.load(sys.stdin); d.pop("cycles"); json.dump(d, sys.stdout)' \
      > "$work/ball_knn.json.tmp"
  mv "$work/ball_knn.json.tmp" "$work/ball_knn.json"
fi

# The library on the base (the task's "library" section): the base's stored actions on 300 goals,
# the planner on 40, 12 rounds of the library on 300 goals each, 18 rounds of sequences, then 6
# rounds of sequences holding within 0.05 rad (library.tight_rounds, tight_hold).
if [ ! -f "$work/ball.done" ]; then
  # shellcheck disable=SC2086
  "$fingergait" train --task ball --library "$work/ball_knn.json" --out "$work/ball.json" \
    --threads "$threads" --resume --seed 1 $assets_option
  touch "$work/ball.done"
fi
echo "ball policy: $work/ball.json (with ball.cycles); ship it with: cp $work/ball.json $work/ball.cycles assets/policies/"
