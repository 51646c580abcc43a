"""scipy.optimize.differential_evolution on Rosenbrock-10 and Rastrigin-10, the counterpart of
the `de` part of benches/design.rs: the same functions and bounds (Rosenbrock on [-5, 10]^10,
Rastrigin on [-5.12, 5.12]^10), 10 seeds, a budget of 100,000 evaluations, stopping once
f <= 1e-6. SciPy's defaults otherwise (strategy best1bin, popsize 15 -> 150 members, mutation
(0.5, 1) dithered, recombination 0.7, Latin-hypercube init), except: polish=False (the final
L-BFGS-B polish would spend evaluations outside the DE and is not part of the comparison),
tol=0 and atol=0 (no convergence stop before the budget), maxiter so that the budget is the
limit. Every objective call is counted; "evaluations to target" is the number of the first call
that returned f <= 1e-6, counted the same way as in benches/design.rs.

Usage: target/bench-venv/bin/python benches/scipy_de.py [--out target/bench-results/scipy-de.json]
"""
import argparse
import json
import statistics
import time

import numpy as np
import scipy
from scipy.optimize import differential_evolution

TARGET = 1e-6
BUDGET = 100_000
SEEDS = 10
DIM = 10


def rosenbrock(x):
    return float(np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2))


def rastrigin(x):
    return float(10.0 * x.size + np.sum(x * x - 10.0 * np.cos(2.0 * np.pi * x)))


class Reached(Exception):
    pass


def run(f, lo, hi, seed):
    state = {"n": 0, "hit": None, "best": np.inf}

    def counted(x):
        if state["n"] >= BUDGET:
            raise Reached()
        v = f(x)
        state["n"] += 1
        state["best"] = min(state["best"], v)
        if v <= TARGET and state["hit"] is None:
            state["hit"] = state["n"]
        return v

    popsize = 15
    maxiter = BUDGET // (popsize * DIM) - 1
    t0 = time.perf_counter()
    try:
        differential_evolution(
            counted, [(lo, hi)] * DIM, seed=seed, polish=False, tol=0, atol=0,
            maxiter=maxiter, popsize=popsize,
            callback=lambda intermediate_result: state["hit"] is not None)
    except Reached:
        pass
    return {
        "seed": seed,
        "success": state["hit"] is not None,
        "evaluations_to_target": state["hit"],
        "evaluations": state["n"],
        "best_f": state["best"],
        "seconds": time.perf_counter() - t0,
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="target/bench-results/scipy-de.json")
    args = ap.parse_args()
    out = {"scipy": scipy.__version__, "numpy": np.__version__,
           "settings": {"budget": BUDGET, "target": TARGET, "dim": DIM, "strategy": "best1bin",
                        "popsize": 15, "polish": False}}
    for name, f, lo, hi in [("rosenbrock10", rosenbrock, -5.0, 10.0),
                            ("rastrigin10", rastrigin, -5.12, 5.12)]:
        runs = [run(f, lo, hi, s) for s in range(SEEDS)]
        hits = [r["evaluations_to_target"] for r in runs if r["success"]]
        out[name] = {
            "successes": len(hits), "seeds": SEEDS,
            "median_evaluations_to_target": statistics.median_low(hits) if hits else None,
            "max_evaluations_to_target": max(hits) if hits else None,
            "runs": runs,
        }
        print(f"scipy DE {name}: {len(hits)}/{SEEDS} reached {TARGET:g}, median evaluations "
              f"{out[name]['median_evaluations_to_target']}")
    with open(args.out, "w") as fh:
        json.dump(out, fh, indent=2)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
