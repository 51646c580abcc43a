#!/usr/bin/env python3
"""Issue 13's benchmark: continuing one branch over a range against the brute-force sweep of the
same range, both on the release command line, in one run of this script.

    cargo build --release --bin rattlelab
    python3 benches/continuation_vs_sweep.py [--cli target/release/rattlelab] [--runs 5]

The range is that of scenarios/continue-bouncing-ball.json (the bouncing-ball limit, H from 4.3 to
2 rad/s). Timed, each `--runs` times (best and median wall-clock time of the whole process, JSON
printed and discarded):

- `rattlelab continue` on the preset with `switch_branches: false`: one branch (the period-1
  orbit, stable and unstable, round its fold), with its period doubling and fold located;
- the preset as shipped (it also switches onto the period-2 and period-4 branches);
- `rattlelab sweep` over the same parameter range with the scenario's default run (200 transient
  + 100 recorded periods a value): started by continuation from the preset's `initial` (so that it
  follows the bouncing orbit), with as many values as the one branch has points and with 400
  values (the size of the project's other diagram benchmarks); and cold (each value from rest on
  flank 0, the sweep's default) with 400 values.

For each it prints what it found: the continuation's located bifurcations; for a sweep, where its
one-impact motion changes period between 1 and 2 (the period doubling, to within its step) and
the longest run of period-1 one-impact motion (its end towards `to` is the fold, to within its
step). Standard library only; a markdown table goes to standard output.
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cli, cmd, doc, runs):
    """Runs `cli cmd FILE` `runs` times on the document; returns (best s, median s, output)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(doc, f)
        path = f.name
    times, out = [], None
    try:
        for _ in range(runs):
            t0 = time.perf_counter()
            p = subprocess.run([cli, cmd, path], capture_output=True, check=True)
            times.append(time.perf_counter() - t0)
            out = json.loads(p.stdout)
    finally:
        os.unlink(path)
    return min(times), statistics.median(times), out


def one_impact(p, n):
    """Whether a sweep point is period-n motion with one impact a period."""
    return p["motion"]["period"] == n and p["motion"]["impacts_per_period"] == 1.0


def found_in_sweep(result, step):
    """What the sweep shows of the period doubling and the fold, in words."""
    points = result["branches"][0]["points"]
    words = []
    for a, b in zip(points, points[1:]):
        if one_impact(a, 2) and one_impact(b, 1):
            words.append(f"period 2 -> 1 between {a['value']:.6g} and {b['value']:.6g}")
            break
    runs, start = [], None
    for i, p in enumerate(points + [None]):
        if p is not None and one_impact(p, 1):
            start = i if start is None else start
        elif start is not None:
            runs.append((i - start, start, i - 1))
            start = None
    if runs and max(runs)[0] > 1:
        _, first, last = max(runs)
        words.append(f"one-impact period 1 from {points[first]['value']:.6g} "
                     f"to {points[last]['value']:.6g}")
    else:
        words.append("no run of one-impact period-1 motion")
    return "; ".join(words) + f" (step {step:.3g})"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=os.path.join(ROOT, "target", "release", "rattlelab"))
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    with open(os.path.join(ROOT, "scenarios", "continue-bouncing-ball.json")) as f:
        preset = json.load(f)
    load0 = open("/proc/loadavg").read().split()[:3] if os.path.exists("/proc/loadavg") else []
    one = dict(preset, switch_branches=False)
    rows = []
    best, med, res = timed(args.cli, "continue", one, args.runs)
    points = len(res["branches"][0]["points"])
    found = ", ".join(f"{b['kind']} at {b['value']:.10g}" for b in res["bifurcations"])
    rows.append((f"`continue`, one branch (switch_branches false): {points} points", best, med, found))
    best, med, res = timed(args.cli, "continue", preset, args.runs)
    per = "+".join(str(len(b["points"])) for b in res["branches"])
    periods = ", ".join(str(b["period"]) for b in res["branches"])
    rows.append((f"`continue`, the preset (branches of period {periods}: {per} points)", best,
                 med, f"{len(res['bifurcations'])} bifurcations"))
    for start, steps in (("continuation", points), ("continuation", 400), ("cold", 400)):
        sweep = {
            "scenario": preset["scenario"],
            "parameter": preset["parameter"],
            "from": preset["from"],
            "to": preset["to"],
            "steps": steps,
            "start": start,
        }
        if start == "continuation":
            sweep["run"] = {"initial": preset["initial"]}
        best, med, res = timed(args.cli, "sweep", sweep, args.runs)
        step = abs(preset["to"] - preset["from"]) / (steps - 1)
        what = found_in_sweep(res, step)
        rows.append((f"`sweep`, {start}, 200 + 100 periods a value: {steps} values", best, med,
                     what))
    load1 = open("/proc/loadavg").read().split()[:3] if os.path.exists("/proc/loadavg") else []
    print(f"load average before {' '.join(load0)}, after {' '.join(load1)}; {args.runs} runs each")
    print()
    print("| run | best (s) | median (s) | found |")
    print("|---|---|---|---|")
    for name, b, m, what in rows:
        print(f"| {name} | {b:.3f} | {m:.3f} | {what} |")


if __name__ == "__main__":
    main()
