#!/usr/bin/env python3
"""Thread scaling of the CLI's parallel jobs (BENCHMARKS.md, "All cores: the speed-up per job").

Runs every job with RAYON_NUM_THREADS=1 and =2, alternately, --runs times each, and prints a
Markdown table: best and median wall time per thread count and the speed-ups (best over best,
median over median), with the load average before and after. Outputs are compared: the two
thread counts must print identical bytes.

    cargo build --release --bin rattlelab
    python3 benches/thread_scaling.py [--runs 5] [--cli target/release/rattlelab] [--only map,...]
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def documents(tmp):
    """The jobs: (name, argv after the CLI, what)."""
    def write(name, doc):
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            json.dump(doc, f)
        return path

    sc = os.path.join(ROOT, "scenarios")
    gearbox = json.load(open(os.path.join(sc, "table2-gearbox.json")))
    gearbox["run"] = {"transient_periods": 2000, "record_periods": 1000}
    optimize = json.load(open(os.path.join(sc, "optimize-table2.json")))
    optimize["seeds"] = 1
    optimize["algorithms"] = ["de", "ga"]
    seeds = json.load(open(os.path.join(sc, "optimize-table2.json")))
    seeds["seeds"] = 4
    seeds["algorithms"] = ["sa"]
    seeds["budget"] = 60
    return [
        ("sweep", ["sweep", os.path.join(sc, "sweep-backlash.json")],
         "`sweep-backlash` preset: 400 values, cold"),
        ("map", ["map", write("map.json", {
            "scenario": "table1",
            "x": {"parameter": "backlash", "from": 1e-5, "to": 4e-4, "steps": 60},
            "y": {"parameter": "drag_force", "from": 0.1, "to": 1.5, "steps": 40}})],
         "Table 1, 60 × 40 cells (backlash × drag), 200 + 100 periods"),
        ("basins", ["basins", os.path.join(sc, "basins-bouncing-ball.json")],
         "`basins-bouncing-ball` preset: 41 × 41 cells"),
        ("gearbox", ["gearbox", write("gearbox.json", gearbox)],
         "`table2-gearbox`, 2000 + 1000 periods per idler: 14 distinct idler runs"),
        ("runup", ["runup", os.path.join(sc, "runup-table2.json")],
         "`runup-table2` preset: 23 rpm × 5 speeds × 4 idlers"),
        ("optimize", ["optimize", write("optimize.json", optimize)],
         "`optimize-table2`, one seed, DE and GA (150 evaluations each, populations of 10)"),
        ("seeds", ["optimize", write("seeds.json", seeds)],
         "`optimize-table2`, SA alone (one evaluation at a time), 4 seeds of 60 evaluations side by side"),
    ]


def loadavg():
    return os.getloadavg()[0]


def cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(cli, argv, threads):
    """Wall time, CPU time (user + system) and standard output of one run."""
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    c0, t0 = cpu(), time.perf_counter()
    out = subprocess.run([cli] + argv, env=env, capture_output=True, check=True).stdout
    return time.perf_counter() - t0, cpu() - c0, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--cli", default=os.path.join(ROOT, "target", "release", "rattlelab"))
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    only = set(filter(None, a.only.split(",")))
    print(f"date {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {os.cpu_count()} cores")
    print("| job | what | 1 thread: best (median) s | 2 threads: best (median) s "
          "| speed-up best (median) | CPU s, 1 / 2 threads (median) | load average |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, argv, what in documents(tmp):
            if only and name not in only:
                continue
            times = {1: [], 2: []}
            cpus = {1: [], 2: []}
            outs = {}
            l0 = loadavg()
            run(a.cli, argv, 2)  # warm the page cache
            for _ in range(a.runs):
                for t in (1, 2):
                    dt, ct, out = run(a.cli, argv, t)
                    times[t].append(dt)
                    cpus[t].append(ct)
                    outs.setdefault(t, out)
                    if out != outs[t]:
                        sys.exit(f"{name}: the output changed between runs")
            if outs[1] != outs[2]:
                sys.exit(f"{name}: 1 and 2 threads print different outputs")
            l1 = loadavg()
            b1, b2 = min(times[1]), min(times[2])
            m1, m2 = statistics.median(times[1]), statistics.median(times[2])
            c1, c2 = statistics.median(cpus[1]), statistics.median(cpus[2])
            print(f"| {name} | {what} | {b1:.3f} ({m1:.3f}) | {b2:.3f} ({m2:.3f}) "
                  f"| {b1 / b2:.2f} ({m1 / m2:.2f}) | {c1:.2f} / {c2:.2f} "
                  f"| {l0:.1f} → {l1:.1f} |", flush=True)


if __name__ == "__main__":
    main()
