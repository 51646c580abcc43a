"""scikit-learn GaussianProcessRegressor on the Kriging comparison's data, the counterpart of
the `kriging` part of benches/design.rs, which writes the training and test points to
target/bench-results/kriging-data.json (Branin 30 points, Hartmann-6 60, Rosenbrock-10 on
[-2, 2]^10 100; 1000 test points each; seeded Latin hypercubes).

Settings chosen to match our Kriging's defaults: inputs scaled to the unit cube by the bounds,
kernel ConstantKernel * RBF with one length scale per input in [0.01, 5] (ours: [0.01, 5] in
unit-cube units), normalize_y=True (the constant mean), alpha=1e-10 (our fixed nugget),
4 optimiser starts (n_restarts_optimizer=3; ours: 4 starts). Fit time: best of 3 fits (median
beside it); RMSE on the 1000 test points.

Usage: target/bench-venv/bin/python benches/sklearn_gp.py
         [--data target/bench-results/kriging-data.json] [--out target/bench-results/sklearn-gp.json]
"""
import argparse
import json
import statistics
import time
import warnings

import numpy as np
import sklearn
from sklearn.exceptions import ConvergenceWarning
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import RBF, ConstantKernel


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", default="target/bench-results/kriging-data.json")
    ap.add_argument("--out", default="target/bench-results/sklearn-gp.json")
    args = ap.parse_args()
    out = {"sklearn": sklearn.__version__}
    for case in json.load(open(args.data)):
        lo, hi = np.array(case["lower"]), np.array(case["upper"])
        xt = (np.array(case["x_train"]) - lo) / (hi - lo)
        yt = np.array(case["y_train"])
        xv = (np.array(case["x_test"]) - lo) / (hi - lo)
        yv = np.array(case["y_test"])
        d = xt.shape[1]
        times, gp = [], None
        for _ in range(3):
            kernel = ConstantKernel(1.0, (1e-6, 1e6)) * RBF(np.ones(d) * 0.5, (1e-2, 5.0))
            gp = GaussianProcessRegressor(kernel=kernel, alpha=1e-10, normalize_y=True,
                                          n_restarts_optimizer=3, random_state=0)
            t0 = time.perf_counter()
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", ConvergenceWarning)
                gp.fit(xt, yt)
            times.append(time.perf_counter() - t0)
        rmse = float(np.sqrt(np.mean((gp.predict(xv) - yv) ** 2)))
        out[case["name"]] = {"rmse": rmse, "fit_s": min(times),
                             "fit_median_s": statistics.median(times),
                             "kernel": str(gp.kernel_)}
        print(f"sklearn GP {case['name']} ({d}D, {len(yt)} points): RMSE {rmse:.4e}, "
              f"fit {min(times):.3f} s")
    with open(args.out, "w") as fh:
        json.dump(out, fh, indent=2)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
