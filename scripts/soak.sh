#!/usr/bin/env bash
# Soak (issue 12): each task runs random goals one after another with random pushes for an hour
# of simulated time (`fingergait soak`), twice with the same seed. It prints, per task, the
# goals, successes, drops, NaN resets and resident-memory growth, and fails when memory grew by
# 10 % or more after the first minute, when the simulation blew up (a NaN reset), or when the
# two runs differ. .ci/run runs the default.
#   scripts/soak.sh [SIMULATED-SECONDS [TASK...]]   default 3600 s, knob, jar and ball
# Stored actions only (--refine 0): the planner's budgeted clock would make the same hour cost
# hours of wall time. Reports go to build/soak/<task>-<run>.json.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-3600}"
shift || true
tasks=(knob jar ball)
[ $# -eq 0 ] || tasks=("$@")
bin="${FINGERGAIT_BIN:-build/app/fingergait}"
[ -x "$bin" ] || { echo "soak.sh: no $bin; build first (scripts/setup.sh build)" >&2; exit 2; }
out=build/soak
mkdir -p "$out"

# Both runs side by side, one per core.
for task in "${tasks[@]}"; do
  for run in 1 2; do
    "$bin" soak --task "$task" --seconds "$seconds" --seed 1 --refine 0 --json \
      >"$out/$task-$run.json" &
  done
  wait
done

python3 - "$out" "${tasks[@]}" <<'PY'
import json, sys
out, tasks = sys.argv[1], sys.argv[2:]
failed = False
print(f"{'task':6} {'sim s':>7} {'goals':>6} {'reached':>8} {'free':>5} {'drops':>6} {'NaN':>4} "
      f"{'pushes':>7} {'RSS KiB':>15} {'growth':>7} {'wall s':>7}  same seed, same run")
for task in tasks:
    a, b = (json.load(open(f"{out}/{task}-{r}.json"))["summary"] for r in (1, 2))
    keys = ("simulated_seconds", "goals", "successes", "drops", "nan_resets", "pushes", "state_hash")
    same = all(a[k] == b[k] for k in keys)
    samples = json.load(open(f"{out}/{task}-1.json"))["samples"]
    warm = samples[1]["rss_kib"] if len(samples) > 2 else -1
    growth = a["rss_growth"]
    # A growth of -1 means too few samples to tell (a run shorter than two samples).
    ok = same and growth < 0.10 and a["nan_resets"] == 0
    failed |= not ok
    print(f"{task:6} {a['simulated_seconds']:7.0f} {a['goals']:6} {a['successes']:8} "
          f"{a['already_met']:5} {a['drops']:6} {a['nan_resets']:4} {a['pushes']:7} "
          f"{warm:>7}->{a['rss_kib']:<7} {100 * growth:6.1f}% {a['wall_seconds']:7.0f}  "
          f"{'yes' if same else 'NO'}")
sys.exit(1 if failed else 0)
PY
