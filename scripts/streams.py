#!/usr/bin/python3
"""Goal streams: `fingergait eval --sequential --keep-going` on many seeds, summed the way the
in-hand benchmarks count them (README, "The ball against the field").

  scripts/streams.py --task ball --seeds 101-120 --goals 100 [--assets DIR] [--policy FILE]
                     [--jobs 2] [--json] [-- EXTRA EVAL ARGS...]

For each seed it runs one sequence of --goals goals (going on after a miss; a dropped object
starts again from the start pose) and reads back the summary. It prints, over the seeds, the
median first run of consecutive successes (the goals reached in a row from the start: Dactyl's
figure), the share of goals reached and the share that ended in a drop, with each seed's first
run. Seeds run --jobs at a time, each eval on one thread, so the figures do not depend on --jobs.
Exit status 0, or 2 for bad arguments or an eval that failed (its message is printed).
"""

import argparse
import json
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def seed_list(text):
    """'101-120' or '1,2,5' to a list of ints."""
    seeds = []
    for part in text.split(","):
        if "-" in part:
            first, last = part.split("-", 1)
            seeds.extend(range(int(first), int(last) + 1))
        else:
            seeds.append(int(part))
    if not seeds:
        raise argparse.ArgumentTypeError("expected seeds like 101-120 or 1,2,5")
    return seeds


def run_seed(args, seed):
    command = [args.fingergait, "eval", "--task", args.task, "--goals", str(args.goals),
               "--seed", str(seed), "--sequential", "--keep-going", "--threads", "1", "--json"]
    if args.assets:
        command += ["--assets", args.assets]
    if args.policy:
        command += ["--policy", args.policy]
    command += args.extra
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"seed {seed}: {' '.join(command)}: {done.stderr.strip()}")
    return json.loads(done.stdout)["summary"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--task", default="ball")
    parser.add_argument("--seeds", type=seed_list, default=seed_list("101-120"))
    parser.add_argument("--goals", type=int, default=100)
    parser.add_argument("--assets")
    parser.add_argument("--policy")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--fingergait", default="build/app/fingergait")
    parser.add_argument("extra", nargs="*", help="more eval arguments, after --")
    args = parser.parse_args()
    if args.goals < 1 or args.jobs < 1:
        parser.error("--goals and --jobs must be positive")
    try:
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            summaries = list(pool.map(lambda s: run_seed(args, s), args.seeds))
    except RuntimeError as e:
        print(f"streams.py: {e}", file=sys.stderr)
        return 2
    first_runs = [s["consecutive_successes"] for s in summaries]
    goals = sum(s["goals"] for s in summaries)
    reached = sum(round(s["success_rate"] * s["goals"]) for s in summaries)
    drops = sum(s["drops"] for s in summaries)
    free = sum(s["already_met"] for s in summaries)
    result = {
        "task": args.task,
        "seeds": args.seeds,
        "goals_per_seed": args.goals,
        "median_first_run": statistics.median(first_runs),
        "first_runs": first_runs,
        "success_per_goal": reached / goals,
        "drops_per_goal": drops / goals,
        "already_met": free,
        "median_rotation_error": statistics.median(s["median_rotation_error"] for s in summaries),
    }
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{args.task}: median first run {result['median_first_run']} over {len(args.seeds)} "
              f"seeds of {args.goals} goals; {100 * result['success_per_goal']:.1f} % of goals "
              f"reached, {100 * result['drops_per_goal']:.2f} % dropped, {free} met at the start; "
              f"first runs {' '.join(map(str, first_runs))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
