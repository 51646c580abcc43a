#!/usr/bin/env python3
"""The rattle model as a Python user would solve it with SciPy, timed against rattlelab.

`scipy.integrate.solve_ivp` (DOP853 by default, rtol 1e-10, atol 1e-13) integrates the gap
z = x - y with z'' = -F/m - y''(t) and two terminal events, z = 0 (flank 0) and z = j (flank 1),
both on down-crossings of the gap to the flank. At each event the integration stops, Newton's
restitution law z'+ = -r z'- is applied, and solve_ivp is restarted. Chatter and sticking follow
the same rule and chatter speed as rattlelab (docs/model.md section 1): a rebound slower than
`run.chatter_speed` while the drive presses the idler onto the flank starts sticking; the idler
is released at the next sign change of the release function y'' + F/m, located by scanning a
grid of T/400 and refining with brentq.

Usage (from the repository root, after `cargo build --release`):
    python3 benches/scipy_solve_ivp.py [--scenario scenarios/table1.json] [--periods 20]
        [--repeat 3] [--compare-periods 3] [--method DOP853] [--cli target/release/rattlelab]
        [--out target/bench-results/scipy.json]

It prints a summary and writes JSON: periods per second of the solve_ivp loop over
`--periods` periods from rest (transient 0), the best of `--repeat` runs, and its impact times over the first
`--compare-periods` periods matched one by one against `rattlelab simulate` on the same
scenario (max and median |dt|). The scenario's `run` settings other than chatter_speed are
replaced by these run lengths.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq


class Model:
    """The scenario in SI units, with the driving tooth's motion in closed form."""

    def __init__(self, doc):
        p, e, run = doc["pair"], doc["excitation"], doc.get("run", {})
        self.rd = p["driver_radius"]
        if "mass" in p:
            self.m = p["mass"]
        else:
            self.m = p["inertia"] / p["idler_radius"] ** 2
        if "drag_force" in p:
            force = p["drag_force"]
        else:
            force = p.get("drag_torque", 0.0) / p["idler_radius"]
        self.a = force / self.m  # drag deceleration F/m, m/s^2
        self.j = p["backlash"]
        self.r = p["restitution"]
        self.period = e["period"]
        h = e["harmonics"]
        self.omega = np.array([k["order"] * 2 * math.pi / self.period for k in h])
        self.amp = np.array([k["amplitude"] for k in h])
        self.phase = np.array([k.get("phase", 0.0) for k in h])
        self.vc = run.get("chatter_speed", 1e-3 * self.rd * float(self.amp.sum()))

    def y_dot(self, t):
        return self.rd * float(np.sum(self.amp * np.sin(self.omega * t + self.phase)))

    def y_ddot(self, t):
        return self.rd * float(np.sum(self.amp * self.omega * np.cos(self.omega * t + self.phase)))

    def release_fn(self, t):
        """y'' + F/m: flank 0 is pressed while it is > 0, flank 1 while it is < 0."""
        return self.y_ddot(t) + self.a

    def pressed(self, flank, t):
        h = self.release_fn(t)
        return h > 0 if flank == 0 else h < 0

    def next_release(self, flank, t0, t_end):
        """First time after t0 where the flank stops being pressed (or None before t_end)."""
        step = self.period / 400
        t = t0
        while t < t_end:
            t1 = min(t + step, t_end)
            if not self.pressed(flank, t1):
                root = brentq(self.release_fn, t, t1, xtol=1e-15, rtol=4 * np.finfo(float).eps)
                # Step just past the root so that the flight starts where it is not pressed.
                while self.pressed(flank, root):
                    root = np.nextafter(root, math.inf)
                return root
            t = t1
        return None


def simulate(model, t_end, method="DOP853", rtol=1e-10, atol=1e-13):
    """Runs from rest on flank 0 (or flight from rest when flank 0 is not pressed) to t_end.

    Returns the impacts as dicts {t, flank, relative_speed} and the number of solve_ivp calls.
    """
    j, r = model.j, model.r

    def rhs(t, s):
        return [s[1], -model.a - model.y_ddot(t)]

    def hit0(t, s):
        return s[0]

    def hit1(t, s):
        return j - s[0]

    for ev in (hit0, hit1):
        ev.terminal = True
        ev.direction = -1

    impacts = []
    calls = 0
    t = 0.0
    stuck = 0 if model.pressed(0, 0.0) else None
    z, zd = 0.0, 0.0
    while t < t_end:
        if stuck is not None:
            rel = model.next_release(stuck, t, t_end)
            if rel is None:
                break
            t, z, zd, stuck = rel, (0.0 if stuck == 0 else j), 0.0, None
            continue
        calls += 1
        sol = solve_ivp(
            rhs, (t, t_end), [z, zd], method=method, rtol=rtol, atol=atol, events=(hit0, hit1)
        )
        if sol.status != 1:  # reached t_end without an event
            break
        flank = 0 if len(sol.t_events[0]) else 1
        te = float(sol.t_events[flank][0])
        u = float(sol.y_events[flank][0][1])  # approach speed z'-
        impacts.append({"t": te, "flank": flank, "relative_speed": u})
        t, z, zd = te, (0.0 if flank == 0 else j), -r * u
        if r * abs(u) < model.vc and model.pressed(flank, te):
            stuck = flank
    return impacts, calls


def match(reference, other):
    """Pairs impacts one by one as benches/baseline/matching.rs does; returns |dt| values."""
    diffs = []
    i = k = 0
    while i < len(reference) and k < len(other):
        t = reference[i]["t"]
        before = t - reference[i - 1]["t"] if i > 0 else math.inf
        after = reference[i + 1]["t"] - t if i + 1 < len(reference) else math.inf
        tol = 0.5 * min(before, after)
        d = other[k]["t"] - t
        if reference[i]["flank"] == other[k]["flank"] and abs(d) < tol:
            diffs.append(abs(d))
            i += 1
            k += 1
        elif other[k]["t"] < t:
            k += 1
        else:
            i += 1
    return diffs


def rattlelab_impacts(cli, doc):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(doc, f)
        path = f.name
    try:
        out = subprocess.run([cli, "simulate", path], check=True, capture_output=True, text=True)
    finally:
        os.unlink(path)
    return json.loads(out.stdout)["impacts"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="scenarios/table1.json")
    ap.add_argument("--periods", type=int, default=20, help="periods timed")
    ap.add_argument("--repeat", type=int, default=3, help="timed runs (the best is reported)")
    ap.add_argument("--compare-periods", type=int, default=3, help="periods compared")
    ap.add_argument("--method", default="DOP853")
    ap.add_argument("--rtol", type=float, default=1e-10)
    ap.add_argument("--atol", type=float, default=1e-13)
    ap.add_argument("--cli", default="target/release/rattlelab")
    ap.add_argument("--out", default="target/bench-results/scipy.json")
    args = ap.parse_args()

    with open(args.scenario) as f:
        doc = json.load(f)
    model = Model(doc)

    times = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        impacts, calls = simulate(model, args.periods * model.period, args.method, args.rtol,
                                  args.atol)
        times.append(time.perf_counter() - start)
    elapsed = min(times)  # the run least disturbed by other work on the machine
    rate = args.periods / elapsed

    cmp_doc = json.loads(json.dumps(doc))
    run = {"transient_periods": 0, "record_periods": args.compare_periods}
    if "chatter_speed" in doc.get("run", {}):
        run["chatter_speed"] = doc["run"]["chatter_speed"]
    cmp_doc["run"] = run
    ours = rattlelab_impacts(args.cli, cmp_doc)
    t_cmp = args.compare_periods * model.period
    theirs = [i for i in impacts if i["t"] < t_cmp]
    if args.periods < args.compare_periods:
        theirs, _ = simulate(model, t_cmp, args.method, args.rtol, args.atol)
    diffs = match(ours, theirs)
    result = {
        "method": args.method,
        "rtol": args.rtol,
        "atol": args.atol,
        "periods": args.periods,
        "seconds": elapsed,
        "seconds_all_runs": times,
        "periods_per_s": rate,
        "solve_ivp_calls": calls,
        "impacts": len(impacts),
        "compare_periods": args.compare_periods,
        "reference_impacts": len(ours),
        "compared_impacts": len(theirs),
        "matched": len(diffs),
        "max_abs_dt_s": max(diffs) if diffs else None,
        "median_abs_dt_s": float(np.median(diffs)) if diffs else None,
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "scipy": __import__("scipy").__version__,
    }
    print(
        f"solve_ivp {args.method} rtol={args.rtol:g} atol={args.atol:g}: "
        f"{args.periods} periods in {elapsed:.2f} s = {rate:.1f} periods/s "
        f"({calls} solve_ivp calls, {len(impacts)} impacts); first {args.compare_periods} "
        f"periods: {len(diffs)}/{len(ours)} impacts matched (it found {len(theirs)}), "
        f"max |dt| {result['max_abs_dt_s']:.3e} s, median {result['median_abs_dt_s']:.3e} s"
    )
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w") as f:
        json.dump(result, f, indent=2)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
