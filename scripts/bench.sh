#!/usr/bin/env bash
# Runs the whole benchmark suite and prints one markdown table (the one in BENCHMARKS.md):
#   1. native: criterion `quick` group (benches/solver.rs), Table 1 preset and 10,000 periods
#   2. the paper's fixed-step method at 1e-6 s: speed ratio, impact-time errors, convergence,
#      and the solver against closed-form impact times (benches/compare.rs)
#   3. scipy solve_ivp (DOP853, rtol 1e-10, atol 1e-13) on Table 1 (benches/scipy_solve_ivp.py)
#   4. the wasm build in Node (benches/wasm_node.mjs)
#   5. analysis: 400-value bifurcation diagrams on one core and all cores, and the Table 2
#      gearbox's Y_r (benches/analysis.rs, criterion group `gearbox`); the same in wasm in Node
#      (benches/wasm_analysis.mjs); the bifurcation diagrams in the page with its workers
#      (scripts/build-web.sh, benches/page_bifurcation.mjs, tests/e2e/bench-bifurcation.mjs)
#   6. low-noise design: DE against scipy's differential_evolution, DE/SA/GA/the Kriging loop on
#      the gearbox, Kriging against egobox-gp and scikit-learn (benches/design.rs,
#      benches/scipy_de.py, benches/sklearn_gp.py)
# The criterion benches are the workspace member `rattlelab-bench` (benches/Cargo.toml), apart
# from the root package so that the test path never compiles their dependencies; this script
# lints that crate (clippy -D warnings) before it runs any of them.
# Results go to target/bench-results/ (*.json, table.md, and the logs of each step).
# `scripts/bench.sh --table-only` prints the table again from the last results.
#
# Needs: cargo; python3 (numpy and scipy are installed into target/bench-venv on first use);
# node; for wasm the wasm32-unknown-unknown target and a matching wasm-bindgen CLI.
#
# Environment:
#   BENCH_WASM_PKG=path   a Node package to time instead (e.g. pkg/node/rattlelab.js from
#                         scripts/build-web.sh); by default the script builds one from the current
#                         source into target/bench-wasm/node, the way build-web.sh builds pkg/node
#   BENCH_SKIP_WASM=1     skip the wasm step (the table says so)
#   BENCH_SCIPY_PERIODS=N periods timed with solve_ivp (default 20)
#   BENCH_SKIP_PAGE=1     skip the page step (scripts/build-web.sh and headless Chromium)
#   BENCH_ONLY=analysis|design   run only step 5 or 6 (and print the tables from all results)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="$root/target/bench-results"
mkdir -p "$out"
step() { printf '==> %s\n' "$*" >&2; }

only="${BENCH_ONLY:-}"
build_node_pkg() {
    # Build the Node package from the current source (a stale pkg/node would time other
    # code), into target/ so the web build's outputs are left alone; -Oz as
    # scripts/build-web.sh ships it when its wasm-opt is installed.
    step "building the Node package (cargo + wasm-bindgen --target nodejs) into target/bench-wasm"
    cargo build --release --lib --target wasm32-unknown-unknown >&2
    wasm-bindgen --target nodejs --out-dir target/bench-wasm/node \
        target/wasm32-unknown-unknown/release/rattlelab.wasm >&2
    wasm_opt="$(ls target/tools/binaryen-*/node_modules/.bin/wasm-opt 2>/dev/null | head -1 || true)"
    if [[ -n "$wasm_opt" ]]; then
        step "wasm-opt -Oz (as scripts/build-web.sh)"
        "$wasm_opt" -Oz --enable-bulk-memory --enable-nontrapping-float-to-int \
            --enable-sign-ext --enable-mutable-globals --enable-reference-types \
            --enable-multivalue target/bench-wasm/node/rattlelab_bg.wasm \
            -o target/bench-wasm/node/rattlelab_bg.wasm.opt
        mv target/bench-wasm/node/rattlelab_bg.wasm.opt target/bench-wasm/node/rattlelab_bg.wasm
        echo "wasm-opt -Oz" > "$out/wasm-opt"
    else
        echo "no wasm-opt" > "$out/wasm-opt"
    fi
}
venv="$root/target/bench-venv"
ensure_venv() {
    if ! "$venv/bin/python" -c 'import numpy, scipy, sklearn' 2>/dev/null; then
        step "installing numpy, scipy and scikit-learn into ${venv#"$root"/}"
        [[ -x "$venv/bin/python" ]] || python3 -m venv "$venv"
        "$venv/bin/pip" install --quiet numpy scipy scikit-learn >&2
    fi
}

if [[ "${1:-}" != "--table-only" ]]; then
    step "lint the bench crate (cargo clippy -p rattlelab-bench --all-targets -- -D warnings)"
    cargo clippy -p rattlelab-bench --all-targets -- -D warnings >&2
fi

if [[ "${1:-}" != "--table-only" && -z "$only" ]]; then
rm -f "$out"/{compare,scipy,wasm}.json "$out/table.md"
cp /proc/loadavg "$out/loadavg" 2>/dev/null || echo "? ? ?" > "$out/loadavg"

step "cargo build --release (the CLI: reference impacts for scipy and wasm)"
cargo build --release >&2

step "criterion quick group (cargo bench -p rattlelab-bench --bench solver -- quick/)"
cargo bench -p rattlelab-bench --bench solver -- quick/ 2>&1 | tee "$out/criterion-quick.log" >&2

step "fixed-step baseline and accuracy (cargo bench -p rattlelab-bench --bench compare)"
BENCH_RESULTS_DIR="$out" cargo bench -p rattlelab-bench --bench compare 2>&1 | tee "$out/compare.log" >&2

ensure_venv
step "scipy solve_ivp (benches/scipy_solve_ivp.py)"
"$venv/bin/python" benches/scipy_solve_ivp.py --periods "${BENCH_SCIPY_PERIODS:-20}" \
    --cli target/release/rattlelab --out "$out/scipy.json" 2>&1 | tee "$out/scipy.log" >&2

if [[ "${BENCH_SKIP_WASM:-0}" != "1" ]]; then
    pkg="${BENCH_WASM_PKG:-}"
    if [[ -z "$pkg" ]]; then
        build_node_pkg
        pkg=target/bench-wasm/node/rattlelab.js
    else
        echo "as given" > "$out/wasm-opt"
    fi
    step "wasm in Node (benches/wasm_node.mjs --pkg $pkg)"
    node benches/wasm_node.mjs --pkg "$pkg" --cli target/release/rattlelab \
        --out "$out/wasm.json" 2>&1 | tee "$out/wasm.log" >&2
fi
fi

if [[ "${1:-}" != "--table-only" && ( -z "$only" || "$only" == "analysis" ) ]]; then
rm -f "$out"/{analysis,wasm-analysis,page}.json "$out/page-e2e.log"
cp /proc/loadavg "$out/loadavg-analysis" 2>/dev/null || echo "? ? ?" > "$out/loadavg-analysis"
step "bifurcation diagrams and the gearbox (cargo bench -p rattlelab-bench --bench analysis)"
BENCH_RESULTS_DIR="$out" cargo bench -p rattlelab-bench --bench analysis 2>&1 | tee "$out/analysis.log" >&2
if [[ "${BENCH_SKIP_WASM:-0}" != "1" ]]; then
    pkg="${BENCH_WASM_PKG:-}"
    if [[ -z "$pkg" ]]; then
        [[ -n "$only" || ! -f target/bench-wasm/node/rattlelab.js ]] && build_node_pkg
        pkg=target/bench-wasm/node/rattlelab.js
    fi
    [[ -f target/release/rattlelab ]] || cargo build --release >&2
    step "gearbox and sweepPoints in wasm in Node (benches/wasm_analysis.mjs --pkg $pkg)"
    node benches/wasm_analysis.mjs --pkg "$pkg" --cli target/release/rattlelab \
        --out "$out/wasm-analysis.json" 2>&1 | tee "$out/wasm-analysis.log" >&2
fi
if [[ "${BENCH_SKIP_PAGE:-0}" != "1" ]]; then
    step "the page: scripts/build-web.sh, then benches/page_bifurcation.mjs and tests/e2e/bench-bifurcation.mjs"
    bash scripts/build-web.sh >&2
    node benches/page_bifurcation.mjs --runs 3 --out "$out/page.json" 2>&1 | tee "$out/page.log" >&2
    node tests/e2e/bench-bifurcation.mjs 2>&1 | tee "$out/page-e2e.log" >&2
fi
fi

if [[ "${1:-}" != "--table-only" && ( -z "$only" || "$only" == "design" ) ]]; then
rm -f "$out"/{design-de,design-gearbox,design-kriging,kriging-data,scipy-de,sklearn-gp}.json
cp /proc/loadavg "$out/loadavg-design" 2>/dev/null || echo "? ? ?" > "$out/loadavg-design"
ensure_venv
step "low-noise design (cargo bench -p rattlelab-bench --bench design)"
BENCH_RESULTS_DIR="$out" cargo bench -p rattlelab-bench --bench design 2>&1 | tee "$out/design.log" >&2
step "scipy differential_evolution (benches/scipy_de.py)"
"$venv/bin/python" benches/scipy_de.py --out "$out/scipy-de.json" 2>&1 | tee "$out/scipy-de.log" >&2
step "scikit-learn GaussianProcessRegressor (benches/sklearn_gp.py)"
"$venv/bin/python" benches/sklearn_gp.py --data "$out/kriging-data.json" \
    --out "$out/sklearn-gp.json" 2>&1 | tee "$out/sklearn-gp.log" >&2
fi

step "table"
if [[ -f "$out/compare.json" ]]; then
python3 - "$out" <<'PY' | tee "$out/table.md"
import json, os, platform, subprocess, sys

out = sys.argv[1]

def load(name):
    path = os.path.join(out, name)
    return json.load(open(path)) if os.path.exists(path) else None

def criterion_rate(group, bench):
    """Periods per second from criterion's samples and throughput (periods): the fastest sample
    (the one least disturbed by other work on the machine) and criterion's median estimate."""
    base = os.path.join("target", "criterion", group, bench, "new")
    est = json.load(open(os.path.join(base, "estimates.json")))
    sample = json.load(open(os.path.join(base, "sample.json")))
    bench_meta = json.load(open(os.path.join(base, "benchmark.json")))
    periods = bench_meta["throughput"]["Elements"]
    best_ns = min(t / n for t, n in zip(sample["times"], sample["iters"]))
    return periods / (best_ns * 1e-9), periods / (est["median"]["point_estimate"] * 1e-9)

def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except OSError:
        return "?"

def rate(x):
    return f"{x:,.0f}" if x >= 100 else f"{x:,.1f}"

def ratio(x):
    return f"{x:,.0f}×" if x >= 10 else f"{x:.2f}×"

def yes(ok):
    return "**met**" if ok else "**not met**"

cmp_ = load("compare.json")
sp = load("scipy.json")
wa = load("wasm.json")
native, native_med = criterion_rate("quick", "table1_preset")
native_long, native_long_med = criterion_rate("quick", "table1_10k_periods")
native_json, native_json_med = criterion_rate("quick", "table1_preset_json_round_trip")
fs = cmp_["fixed_step_periods_per_s"]
conv = {c["dt_s"]: c for c in cmp_["fixed_step_convergence_first_3_periods"]}
c6 = conv[1e-6]
cf = cmp_["solver_closed_form"]
T = cf["period_s"]

rows = []
ours, ours_med = cmp_["ours_periods_per_s"], cmp_["ours_median_periods_per_s"]
ours_long = cmp_["ours_long_periods_per_s"]
ours_json = cmp_["ours_json_periods_per_s"]
rows.append(("Native, Table 1 preset (300 periods), best single run",
             f"{rate(ours)} periods/s (median {rate(ours_med)})",
             "≥ 100,000 periods/s on one core", yes(ours >= 1e5)))
rows.append(("Native, Table 1 over 10,000 periods, best single run",
             f"{rate(ours_long)} periods/s (median {rate(cmp_['ours_long_median_periods_per_s'])})",
             "(same target)", yes(ours_long >= 1e5)))
rows.append(("Native, Table 1 preset with JSON parse + report serialisation, best single run",
             f"{rate(ours_json)} periods/s (median {rate(cmp_['ours_json_median_periods_per_s'])})",
             "", ""))
rows.append(("Native, criterion `quick`: preset / JSON round trip / 10,000 periods "
             "(fastest sample; criterion median)",
             f"{rate(native)} ({rate(native_med)}) / {rate(native_json)} ({rate(native_json_med)}) / "
             f"{rate(native_long)} ({rate(native_long_med)}) periods/s", "", ""))
rows.append(("Solver impact times vs closed form "
             f"({cf['cases']} constructed impacts, {cf['wrong_first_impact']} wrong)",
             f"max {cf['max_abs_dt_s']:.1e} s = {cf['max_abs_dt_s']/T:.0e} T, "
             f"median {cf['median_abs_dt_s']:.0e} s", "≈ 1e-12 T (docs/model.md §2)",
             yes(cf["wrong_first_impact"] == 0 and cf["max_abs_dt_s"] <= 1e-12 * T)))
rows.append(("Fixed step 1e-6 s (paper), Table 1 preset",
             f"{rate(fs)} periods/s (median {rate(cmp_['fixed_step_median_periods_per_s'])})", "", ""))
rows.append(("Speed ratio, solver / fixed step 1e-6 s (same process and clock)",
             f"{ratio(cmp_['speed_ratio'])}",
             "≥ 1000× at equal or better accuracy", yes(cmp_["speed_ratio"] >= 1000)))
for dt in sorted(conv, reverse=True):
    c = conv[dt]
    rows.append((f"Fixed step {dt:.0e} s vs solver, first 3 periods from rest",
                 f"max \\|Δt\\| {c['max_abs_dt_s']:.2e} s, median {c['median_abs_dt_s']:.2e} s; "
                 f"{c['matched']}/{c['reference_impacts']} impacts matched ({c['compared_impacts']} found); "
                 f"{rate(c['periods_per_s'])} periods/s → solver {ratio(ours / c['periods_per_s'])} faster",
                 "first order: Δt ∝ dt", ""))
w = cmp_["preset_window"]
rows.append(("Fixed step 1e-6 s vs solver, preset's recorded window (100 periods)",
             f"{w['matched']}/{w['reference_impacts']} impacts matched ({w['compared_impacts']} found), "
             f"max \\|Δt\\| {w['max_abs_dt_s']:.2e} s", "", ""))
if sp:
    rows.append((f"scipy solve_ivp {sp['method']} (rtol {sp['rtol']:g}, atol {sp['atol']:g}), "
                 f"{sp['periods']} periods",
                 f"{rate(sp['periods_per_s'])} periods/s → solver {ratio(ours / sp['periods_per_s'])} faster",
                 "≥ 100× faster than solve_ivp", yes(ours / sp["periods_per_s"] >= 100)))
    rows.append((f"scipy vs solver impact times, first {sp['compare_periods']} periods",
                 f"max \\|Δt\\| {sp['max_abs_dt_s']:.2e} s, median {sp['median_abs_dt_s']:.2e} s; "
                 f"{sp['matched']}/{sp['reference_impacts']} matched ({sp['compared_impacts']} found)",
                 "", ""))
if wa:
    r_p = ours_json / wa["preset_periods_per_s"]
    r_l = ours_long / wa["long_periods_per_s"]
    opt = open(os.path.join(out, "wasm-opt")).read().strip()
    rows.append((f"wasm in Node {wa['node']} ({wa['wasm_bytes']:,} bytes, {opt}), Table 1 preset "
                 "via `simulate(json)`",
                 f"{rate(wa['preset_periods_per_s'])} periods/s (native JSON round trip / wasm "
                 f"{ratio(r_p)})",
                 "wasm within 2× of native", yes(r_p <= 2)))
    rows.append(("wasm in Node, Table 1 over 10,000 periods",
                 f"{rate(wa['long_periods_per_s'])} periods/s (native/wasm {ratio(r_l)})",
                 "wasm within 2× of native", yes(r_l <= 2)))
    if "impacts_compared" in wa:
        rows.append(("wasm vs native impacts, Table 1 preset",
                     f"{wa['impacts_bit_identical']}/{wa['impacts_compared']} bit-identical, "
                     f"max \\|Δt\\| {wa['max_abs_dt_vs_native_s']:.1e} s", "", ""))
else:
    rows.append(("wasm in Node", "not run", "wasm within 2× of native", "**not measured**"))

cpu = sh("lscpu | sed -n 's/^Model name: *//p'") or platform.processor()
print(f"Machine: {cpu}, {os.cpu_count()} cores; {sh('rustc --version')}; "
      f"Python {sp['python'] if sp else '?'}, numpy {sp['numpy'] if sp else '?'}, "
      f"scipy {sp['scipy'] if sp else '?'}; Node {wa['node'] if wa else '?'}; "
      f"load average before the run {open(os.path.join(out, 'loadavg')).read().split()[0]}; "
      f"commit {sh('git rev-parse --short HEAD')}{' (dirty tree)' if sh('git status --porcelain -- src benches Cargo.toml') else ''}.")
print()
print("Rates are the best of repeated single runs (the run least disturbed by other work on this")
print("shared machine), medians in brackets; ratios are between best runs. Native, wasm and the")
print("fixed step are timed the same way (warm-up, then single runs for at least 2 s); solve_ivp")
print("is the best of 3 runs of 20 periods.")
print()
print("| Measure | Result | Target | |")
print("|---|---|---|---|")
for r in rows:
    print("| " + " | ".join(r) + " |")
PY
fi

step "analysis and design tables"
python3 - "$out" <<'PY' | tee "$out/table-analysis-design.md"
import json, os, subprocess, sys

out = sys.argv[1]

def load(name):
    path = os.path.join(out, name)
    return json.load(open(path)) if os.path.exists(path) else None

def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
    except OSError:
        return "?"

def yes(ok):
    return "**met**" if ok else "**not met**"

def s(x):
    return f"{x:.2f} s" if x >= 0.1 else f"{x * 1e3:.1f} ms"

an, wa, pg = load("analysis.json"), load("wasm-analysis.json"), load("page.json")
e2e = open(os.path.join(out, "page-e2e.log")).read().strip() if os.path.exists(os.path.join(out, "page-e2e.log")) else None
la = lambda n: open(os.path.join(out, n)).read().split()[0] if os.path.exists(os.path.join(out, n)) else "?"
if an:
    print(f"Analysis: commit {sh('git rev-parse --short HEAD')}; load average before the step {la('loadavg-analysis')}; "
          f"Node {wa['node'] if wa else '?'}; Chromium {pg['chromium'] if pg else '?'}.")
    print()
    print("| Measure | Result | Target | |")
    print("|---|---|---|---|")
    for key, label in [("table1", "Table 1"), ("sweep_backlash", "sweep-backlash preset (drag 0.1 N)")]:
        b = an[f"bifurcation_{key}"]
        head = f"Bifurcation, {label}: {b['values']} values × {b['periods_per_value']} periods, cold"
        print(f"| {head}, natively on one core (sequential `sweep_point`) | {s(b['one_core_s'])} "
              f"(median {s(b['one_core_median_s'])}, {b['one_core_runs']} runs); {b['recorded_impacts']:,} recorded impacts | < 1 s | {yes(b['one_core_s'] < 1)} |")
        print(f"| {head}, natively on all cores (`run_sweep`, {b['threads']} threads) | {s(b['all_cores_s'])} "
              f"(median {s(b['all_cores_median_s'])}, {b['all_cores_runs']} runs) |  |  |")
        if wa:
            w = wa[f"bifurcation_{key}"]
            print(f"| {head}, wasm in Node, one thread (`sweepPoints(json, 0, 400)`) | {s(w['best_s'])} "
                  f"(median {s(w['median_s'])}, {w['runs']} runs) |  |  |")
        if pg and key in pg:
            p = pg[key]
            print(f"| {head}, in the page (headless Chromium, {p['workers']} workers, `benches/page_bifurcation.mjs`) | "
                  f"{s(p['best_s'])} best of {p['runs']} (median {s(p['median_s'])}; first run {s(p['first_s'])}) | < 2 s | {yes(p['best_s'] < 2)} |")
    if e2e:
        line = e2e.splitlines()[0].replace("|", "\\|")
        import re
        m = re.search(r"([0-9.]+) s wall", line)
        print(f"| Bifurcation, Table 1, `tests/e2e/bench-bifurcation.mjs` (one run, fresh page) | {line} | < 2 s | "
              f"{yes(float(m.group(1)) < 2) if m else ''} |")
    g = an["gearbox_table2"]
    print(f"| Gearbox Y_r, Table 2 preset ({g['simulations']} distinct idler runs × {g['periods_per_simulation']} periods), natively, one core | "
          f"{s(g['seconds'])} (median {s(g['median_seconds'])}, {g['runs']} runs); Y_r {g['worst_db']:.2f} dB | < 20 ms | {yes(g['seconds'] < 0.02)} |")
    cpath = os.path.join("target", "criterion", "gearbox", "table2_preset", "new")
    if os.path.exists(cpath):
        est = json.load(open(os.path.join(cpath, "estimates.json")))
        smp = json.load(open(os.path.join(cpath, "sample.json")))
        best = min(t / n for t, n in zip(smp["times"], smp["iters"]))
        print(f"| Gearbox Y_r, criterion `gearbox/table2_preset` (fastest sample; median) | {s(best * 1e-9)} "
              f"({s(est['median']['point_estimate'] * 1e-9)}) | < 20 ms | {yes(best * 1e-9 < 0.02)} |")
    if wa:
        w = wa["gearbox_table2"]
        print(f"| Gearbox Y_r, wasm in Node (`gearbox(json)`) | {s(w['best_s'])} (median {s(w['median_s'])}, {w['runs']} runs); "
              f"Y_r {w['worst_db']:.4f} dB (native {w.get('native_worst_db', float('nan')):.4f}) |  |  |")
    print()

de, sde = load("design-de.json"), load("scipy-de.json")
if de and sde:
    print(f"DE: 10 dimensions, 10 seeds, budget {de['settings']['budget']:,} evaluations, success = f ≤ 1e-6; "
          f"scipy {sde['scipy']}; load average before the step {la('loadavg-design')}.")
    print()
    print("| function | optimiser | successes | evaluations to 1e-6 (median; max) | target: ≥ scipy's successes, no more evaluations |")
    print("|---|---|---|---|---|")
    for fn in ["rosenbrock10", "rastrigin10"]:
        sc = sde[fn]
        def ev(r):
            m = r["median_evaluations_to_target"]
            return "—" if m is None else f"{m:,.0f}; {r['max_evaluations_to_target']:,.0f}"
        print(f"| {fn} | scipy differential_evolution (best1bin, popsize 15, no polish) | {sc['successes']}/10 | {ev(sc)} |  |")
        for v, label in [("de_rand1_paper", "ours, DE/rand/1/bin (paper), NP 50, F 0.5, CR 0.9"),
                         ("jade_current_to_pbest1", "ours, JADE current-to-pbest/1, NP 50, p 0.1, c 0.1")]:
            r = de[f"{fn}/{v}"]
            ok = r["successes"] >= sc["successes"] and (
                sc["median_evaluations_to_target"] is None or
                (r["median_evaluations_to_target"] is not None and r["median_evaluations_to_target"] <= sc["median_evaluations_to_target"]))
            print(f"| {fn} | {label} | {r['successes']}/10 | {ev(r)} | {yes(ok)} |")
    print()

gb = load("design-gearbox.json")
if gb:
    cps = gb["checkpoints"]
    print(f"Gearbox design (scenarios/optimize-table2.json, 10 variables, seed 1): initial Y_r {gb['initial_db']:.2f} dB; "
          "best Y_r (dB) after n true evaluations; total wall time of `run_optimization` for that algorithm alone.")
    print()
    print("| algorithm | " + " | ".join(f"after {n}" for n in cps) + " | evaluations | total time |")
    print("|---|" + "---|" * len(cps) + "---|---|")
    for a, label in [("de", "DE/rand/1"), ("sa", "SA"), ("ga", "GA"), ("sbo", "Kriging loop (EI)")]:
        r = gb[a]
        cells = [f"{v:.2f}" if v is not None else f"{r['best_db']:.2f} (stopped at {r['evaluations']})"
                 for v in r["best_after"]]
        print(f"| {label} | " + " | ".join(cells) + f" | {r['evaluations']} ({r['termination']}) | {r['total_s']:.1f} s |")
    print()

kr, sk = load("design-kriging.json"), load("sklearn-gp.json")
if kr:
    print("Kriging: RMSE on 1000 Latin-hypercube test points; fit time best of 3 (median). "
          "Targets: RMSE ≤ both others; fit time ≤ egobox-gp's.")
    print()
    print("| function | test std | ours RMSE | egobox-gp RMSE | scikit-learn RMSE | ours fit | egobox-gp fit | scikit-learn fit | accuracy | time |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for fn, label in [("branin", "Branin 2D, 30 pts"), ("hartmann6", "Hartmann-6, 60 pts"), ("rosenbrock10", "Rosenbrock-10 on [−2,2]^10, 100 pts")]:
        k = kr[fn]; o, e = k["ours"], k["egobox_gp"]
        sr = sk[fn]["rmse"] if sk else float("nan")
        sf = f"{s(sk[fn]['fit_s'])} ({s(sk[fn]['fit_median_s'])})" if sk else "not run"
        acc = o["rmse"] <= e["rmse"] and (not sk or o["rmse"] <= sr)
        print(f"| {label} | {k['test_std']:.4g} | {o['rmse']:.4g} | {e['rmse']:.4g} | {sr:.4g} | "
              f"{s(o['fit_s'])} ({s(o['fit_median_s'])}) | {s(e['fit_s'])} ({s(e['fit_median_s'])}) | {sf} | "
              f"{yes(acc)} | {yes(o['fit_s'] <= e['fit_s'])} |")
PY
