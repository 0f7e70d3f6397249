#!/bin/sh
# The shipped ball policy's recipe: value iteration, two dataset aggregations, then the cycle
# library grown on top (README, "Shipped policies"). Every step is deterministic for its seed
# and resumable: run the script again after a stop and it continues from the last finished
# step's output and the running step's checkpoint. About 80 min on 2 cores.
#
#   scripts/train_ball.sh [WORK_DIR] [THREADS]  # then: cp WORK_DIR/ball.json WORK_DIR/ball.cycles assets/policies/
#
# FINGERGAIT (the binary, default build/app/fingergait) and ASSETS (an assets folder, default
# the shipped one) may be set in the environment.
set -eu

fingergait=${FINGERGAIT:-build/app/fingergait}
work=${1:-runs/ball}
threads=${2:-2}
mkdir -p "$work"
assets_option=""
if [ -n "${ASSETS:-}" ]; then assets_option="--assets $ASSETS"; fi

# step OUT [train options...]: trains WORK/OUT.json unless an earlier run finished it.
step() {
  out=$1
  shift
  if [ -f "$work/$out.done" ]; then return; fi
  # shellcheck disable=SC2086
  "$fingergait" train --task ball --out "$work/$out.json" --threads "$threads" --resume \
    $assets_option "$@"
  touch "$work/$out.done"
}

step ball_vi --seed 1                                       # 350 states
step ball_dagger1 --aggregate "$work/ball_vi.json" --seed 7    # 3 x 40 goals, the first round teacher-driven
step ball_dagger2 --aggregate "$work/ball_dagger1.json" --seed 8 --rounds 2 --teacher-rounds 0 --goals 30
step ball --library "$work/ball_dagger2.json" --seed 1       # the task's "library" section
echo "ball policy: $work/ball.json (with ball.cycles); ship it with: cp $work/ball.json $work/ball.cycles assets/policies/"
