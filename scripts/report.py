#!/usr/bin/python3
"""One HTML page to look at instead of reading JSON: where a policy fails, how many cycles it
takes, how training went, and what a regress run said.

  scripts/report.py [--eval EVAL.json] [--regress RESULTS.json] [--curve OUT.curve.csv]
                    -o report.html [--png-dir DIR]

  --eval     the output of `fingergait eval --json` (per-goal results and the summary)
  --regress  the results of `fingergait regress SUITE --json RESULTS.json`
  --curve    the learning curve `fingergait train` writes beside its policy (OUT.curve.csv)

At least one input is needed; each adds its sections. The page is self-contained: its PNG plots
are embedded as data URIs, so the one file can be kept as a CI artifact or mailed. --png-dir
also writes the same PNGs as files (for a README or an artifact browser).

Plots: outcome and time to goal against the goal's distance from the start (drops marked), the
distribution of cycles per goal, and mean V and the task error before and after each state's
cycle against the states optimised, one colour per sweep. The regress table lists failures first.
Needs Debian's python3-matplotlib (scripts/setup.sh installs it); the rest is the standard
library.
"""
import argparse
import base64
import csv
import html
import io
import json
import math
import os
import sys

try:
    import matplotlib
except ImportError:
    sys.exit("report.py: needs matplotlib: apt-get install python3-matplotlib, and run it with "
             "Debian's /usr/bin/python3 (the script's own first line)")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the headless backend)

REACHED, MISSED, DROPPED = "#2a9d4b", "#9aa0a6", "#d62728"


def goal_distance_deg(goal):
    """How far a goal is from the start state: the knob's angle, the ball's rotation angle."""
    if "angle" in goal:
        return abs(math.degrees(goal["angle"]))
    w = min(1.0, abs(goal["quat"][0]))
    return math.degrees(2 * math.acos(w))


def outcome(goal_result):
    if goal_result["dropped"]:
        return "dropped"
    return "reached" if goal_result["success"] else "not reached"


def png_bytes(fig):
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    plt.close(fig)
    return buffer.getvalue()


def goals_plot(report):
    """Outcome per distance bin (stacked bars) and time to goal per goal, against distance."""
    goals = report["goals"]
    summary = report["summary"]
    distances = [goal_distance_deg(g["goal"]) for g in goals]
    top = max(distances + [1.0])
    # Degrees per bin: the finest round width that gives at most 9 bars.
    width = next(w for w in (5, 10, 15, 20, 30, 45, 60) if math.ceil(top / w) <= 9)
    bins = int(math.ceil(top / width))
    counts = {k: [0] * bins for k in ("reached", "not reached", "dropped")}
    for d, g in zip(distances, goals):
        counts[outcome(g)][min(int(d // width), bins - 1)] += 1

    fig, (ax_time, ax_rate) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True,
                                           gridspec_kw={"height_ratios": [3, 2]})
    fig.suptitle("%s: %d goals, %.0f %% reached, %d drops" % (
        report.get("task", "?"), len(goals), 100 * summary["success_rate"], summary["drops"]))
    episode = summary.get("episode_seconds", max([g["time_to_goal"] for g in goals] + [1]))
    for kind, colour, marker in (("reached", REACHED, "o"), ("not reached", MISSED, "x"),
                                 ("dropped", DROPPED, "v")):
        xs = [d for d, g in zip(distances, goals) if outcome(g) == kind]
        ys = [g["time_to_goal"] if kind == "reached" else episode
              for d, g in zip(distances, goals) if outcome(g) == kind]
        # Every outcome gets a legend entry (with its count, 0 too): the key of both panels.
        ax_time.scatter(xs, ys, c=colour, marker=marker, s=28, label="%s (%d)" % (kind, len(xs)))
    ax_time.axhline(episode, color=MISSED, lw=0.8, ls="--")
    ax_time.text(0, episode * 1.04, " episode length (%g s): goals not reached and drops"
                 % episode, va="bottom", fontsize=8, color="#555")
    ax_time.set_ylabel("time to goal (s)")
    ax_time.set_ylim(0, episode * 1.15)
    ax_time.legend(loc="center left", fontsize=8, title="outcome", title_fontsize=8)
    ax_time.grid(alpha=0.3)

    lefts = [i * width for i in range(bins)]
    bottom = [0.0] * bins
    for kind, colour in (("reached", REACHED), ("not reached", MISSED), ("dropped", DROPPED)):
        share = [100.0 * c / max(1, sum(counts[k][i] for k in counts))
                 for i, c in enumerate(counts[kind])]
        ax_rate.bar(lefts, share, width=width * 0.9, bottom=bottom, align="edge", color=colour)
        bottom = [b + s for b, s in zip(bottom, share)]
    for i in range(bins):
        n = sum(counts[k][i] for k in counts)
        if n:
            ax_rate.text(lefts[i] + width * 0.45, 102, "n=%d" % n, ha="center", fontsize=7)
    ax_rate.set_ylim(0, 112)
    ax_rate.set_ylabel("goals in bin (%)")
    ax_rate.set_xlabel("goal's distance from the start (degrees of rotation)")
    ax_rate.set_xlim(0, bins * width)
    fig.tight_layout()
    return png_bytes(fig)


def cycles_plot(report):
    """Histogram of gait cycles per goal, stacked by outcome."""
    goals = report["goals"]
    most = max([g["cycles"] for g in goals] + [1])
    edges = [c - 0.5 for c in range(most + 2)]
    fig, ax = plt.subplots(figsize=(8, 4))
    data, colours, labels = [], [], []
    for kind, colour in (("reached", REACHED), ("not reached", MISSED), ("dropped", DROPPED)):
        values = [g["cycles"] for g in goals if outcome(g) == kind]
        if values:
            data.append(values)
            colours.append(colour)
            labels.append("%s (%d)" % (kind, len(values)))
    ax.hist(data, bins=edges, stacked=True, color=colours, label=labels, rwidth=0.85)
    ax.set_xlabel("gait cycles per goal")
    ax.set_ylabel("goals")
    ax.set_title("Cycles per goal (mean %.2f)" % report["summary"]["mean_cycles"])
    ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    return png_bytes(fig)


def read_curve(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "error_before" not in rows[0]:
        raise SystemExit("%s: expected the CSV `fingergait train` writes (sweep,index,states,"
                         "value,mean_value,objective,error_before,error_after,...)" % path)
    return rows


def rolling_mean(values, window):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def learning_plot(rows):
    """Mean V, and the task error before and after each state's cycle, against the states
    optimised so far; one colour per sweep."""
    fig, (ax_v, ax_e) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    sweeps = sorted({int(r["sweep"]) for r in rows})
    window = max(5, len(rows) // 40)
    for n, sweep in enumerate(sweeps):
        colour = colours[n % len(colours)]
        part = [(i + 1, r) for i, r in enumerate(rows) if int(r["sweep"]) == sweep]
        xs = [x for x, _ in part]
        ax_v.plot(xs, [float(r["mean_value"]) for _, r in part], color=colour,
                  label="sweep %d" % sweep)
        before = [float(r["error_before"]) for _, r in part]
        after = [float(r["error_after"]) for _, r in part]
        ax_e.scatter(xs, after, s=5, color=colour, alpha=0.25, lw=0)
        ax_e.plot(xs, rolling_mean(before, window), color=colour, ls="--", lw=1.2)
        ax_e.plot(xs, rolling_mean(after, window), color=colour, lw=1.6,
                  label="sweep %d" % sweep)
    ax_v.set_ylabel("mean V over the states\n(discounted −L_T, higher is better)")
    ax_v.set_title("Learning curve: %d states optimised in %d sweeps" % (len(rows), len(sweeps)))
    ax_v.legend(fontsize=8)
    ax_v.grid(alpha=0.3)
    # Linear: the running means are what matter, and a few near-zero dots would stretch a log
    # axis over six decades.
    ax_e.set_ylim(0, 1.05 * max(float(r["error_before"]) for r in rows))
    ax_e.set_ylabel("task error L_T (rad for the knob)")
    ax_e.set_xlabel("states optimised")
    ax_e.plot([], [], color="k", ls="--", label="before the cycle (mean of %d)" % window)
    ax_e.plot([], [], color="k", label="after the cycle (mean of %d; dots: each)" % window)
    ax_e.legend(fontsize=7, ncol=2)
    ax_e.grid(alpha=0.3)
    fig.tight_layout()
    return png_bytes(fig)


def eval_summary_html(report, source):
    s = report["summary"]
    rows = [("task", report.get("task", "?")), ("goals", s["goals"]),
            ("success rate", "%.1f %%" % (100 * s["success_rate"])),
            ("success rate (goals not met at the start)",
             "%.1f %%" % (100 * s["success_rate_nontrivial"])
             if s["success_rate_nontrivial"] >= 0 else "-"),
            ("median time to goal", "%.2f s" % s["median_time_to_goal"]),
            ("p90 time to goal", "%.2f s" % s["p90_time_to_goal"]),
            ("mean cycles per goal", "%.2f" % s["mean_cycles"]), ("drops", s["drops"])]
    if "consecutive_successes" in s:
        rows.append(("goals reached in a row", s["consecutive_successes"]))
    if "state_hash" in s:
        rows.append(("state_hash", "<code>%s</code>" % html.escape(s["state_hash"])))
    body = "".join("<tr><th>%s</th><td>%s</td></tr>" % (html.escape(k), v if str(v).startswith(
        "<code>") else html.escape(str(v))) for k, v in rows)
    return "<p>From <code>%s</code>.</p><table class='kv'>%s</table>" % (html.escape(source), body)


def regress_html(results, source):
    rows = []
    for case in results["cases"]:
        for e in case["expectations"]:
            rows.append((e["pass"], case["name"], e))
    rows.sort(key=lambda r: r[0])  # failures first; stable, so suite order within each
    out = ["<p>From <code>%s</code> (suite <code>%s</code>): <b>%d failed</b>, %d passed.</p>" % (
        html.escape(source), html.escape(results["suite"]), results["failed"], results["passed"])]
    out.append("<table class='grid'><tr><th>result</th><th>case</th><th>field</th>"
               "<th>expected</th><th>measured</th></tr>")
    for passed, name, e in rows:
        measured = e["measured"]
        if isinstance(measured, float):
            measured = "%.6g" % measured
        out.append("<tr class='%s'><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>"
                   % ("pass" if passed else "fail", "pass" if passed else "FAIL",
                      html.escape(name), html.escape(e["field"]),
                      html.escape(e["expected_text"]), html.escape(str(measured))))
    out.append("</table><p>Commands:</p><ul>")
    for case in results["cases"]:
        out.append("<li><b>%s</b>: <code>fingergait eval %s</code> (%.1f s)</li>" % (
            html.escape(case["name"]), html.escape(" ".join(case["eval"])),
            case["wall_seconds"]))
    out.append("</ul>")
    return "\n".join(out)


STYLE = """
body { font-family: sans-serif; max-width: 60em; margin: 2em auto; color: #222; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: .2em; margin-top: 2em; }
table { border-collapse: collapse; }
table.kv th { text-align: left; padding-right: 2em; font-weight: normal; color: #555; }
table.grid td, table.grid th { border: 1px solid #ccc; padding: .2em .6em; }
tr.fail td { background: #fde2e2; font-weight: bold; }
tr.pass td:first-child { color: #2a9d4b; }
img { max-width: 100%; }
code { background: #f3f3f3; padding: 0 .2em; }
"""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--eval", help="output of `fingergait eval --json`")
    parser.add_argument("--regress", help="results of `fingergait regress SUITE --json FILE`")
    parser.add_argument("--curve", help="OUT.curve.csv written by `fingergait train`")
    parser.add_argument("-o", "--out", required=True, help="HTML file to write")
    parser.add_argument("--png-dir", help="also write the plots as PNG files into this folder")
    args = parser.parse_args(argv)
    if not (args.eval or args.regress or args.curve):
        parser.error("give at least one of --eval, --regress, --curve")

    sections, images = [], []

    def figure(name, data, caption):
        images.append((name, data))
        uri = "data:image/png;base64," + base64.b64encode(data).decode("ascii")
        return "<figure><img src='%s' alt='%s' title='%s'><figcaption>%s</figcaption></figure>" % (
            uri, name, name, html.escape(caption))

    if args.regress:
        with open(args.regress) as f:
            results = json.load(f)
        sections.append(("Regression run", regress_html(results, args.regress)))
    if args.eval:
        with open(args.eval) as f:
            report = json.load(f)
        if "goals" not in report or "summary" not in report:
            raise SystemExit("%s: expected the output of `fingergait eval --json`" % args.eval)
        sections.append(("Evaluation", eval_summary_html(report, args.eval) + figure(
            "goals.png", goals_plot(report),
            "Top: time to goal of each goal against its distance from the start; goals not "
            "reached and drops at the episode length. Bottom: share of outcomes per distance "
            "bin.") + figure("cycles.png", cycles_plot(report),
                             "How many gait cycles each goal took, by outcome.")))
    if args.curve:
        rows = read_curve(args.curve)
        sections.append(("Training", "<p>From <code>%s</code>.</p>" % html.escape(args.curve) +
                         figure("learning.png", learning_plot(rows),
                                "Top: mean value V over the policy's states. Bottom: task error "
                                "before (dashed) and after (solid) each optimised state's cycle, "
                                "as a running mean.")))

    page = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>fingergait report</title>",
            "<style>%s</style></head><body><h1>fingergait report</h1>" % STYLE]
    for title, content in sections:
        page.append("<h2>%s</h2>\n%s" % (html.escape(title), content))
    page.append("</body></html>\n")
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(page))
    os.replace(tmp, args.out)
    if args.png_dir:
        os.makedirs(args.png_dir, exist_ok=True)
        for name, data in images:
            with open(os.path.join(args.png_dir, name), "wb") as f:
                f.write(data)
    print("report: wrote %s (%d plots)" % (args.out, len(images)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
