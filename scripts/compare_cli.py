#!/usr/bin/env python3
"""Runs two builds of the rattlelab CLI (e.g. the current main's and a branch's release binaries)
on the shipped scenarios and the paper-figure presets, and reports how their outputs differ:
byte-identical, or per JSON key the largest absolute difference between corresponding numbers
(`t` is the impact time, s) and any structural difference (a list of another length, a key
present in one only).

    python3 scripts/compare_cli.py OLD_BINARY NEW_BINARY

A solver change that must keep impact times to 1e-15 s passes when every case is identical or
its largest `t` difference is at most 1e-15 s. Exits 1 when a case differs structurally or by
more than that on `t`.
"""
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def run(binary, args, stdin=None):
    out = subprocess.run([binary] + args, input=stdin, capture_output=True, text=True, check=True)
    return out.stdout


def cases(binary):
    """(name, args, stdin) of every case, read through `binary` (the figure presets)."""
    sc = ROOT / "scenarios"
    out = [("table1-simulate", ["simulate", str(sc / "table1.json")], None),
           ("table1-spectrum", ["spectrum", str(sc / "table1.json")], None)]
    for sweep in ["sweep-amplitude", "sweep-backlash", "sweep-mass"]:
        out.append((sweep, ["sweep", str(sc / f"{sweep}.json")], None))
    out.append(("table2-gearbox", ["gearbox", str(sc / "table2-gearbox.json")], None))
    out.append(("runup-table2", ["runup", str(sc / "runup-table2.json")], None))
    out.append(("basins-bouncing-ball", ["basins", str(sc / "basins-bouncing-ball.json")], None))
    for fig in json.loads(run(binary, ["figure", "list", "--json"])):
        fid = fig["id"]
        state = json.loads(run(binary, ["figure", fid]))["state"]
        if "scenario" in state and "sweep" not in state:
            s = json.dumps(state["scenario"])
            out.append((f"figure-{fid}-simulate", ["simulate", "-"], s))
            out.append((f"figure-{fid}-spectrum", ["spectrum", "-"], s))
        if "sweep" in state:
            out.append((f"figure-{fid}-sweep", ["sweep", "-"], json.dumps(state["sweep"])))
        if "map" in state:
            out.append((f"figure-{fid}-map", ["map", "-"], json.dumps(state["map"])))
        if "gearbox" in state and "optimization" not in state:
            out.append((f"figure-{fid}-gearbox", ["gearbox", "-"], json.dumps(state["gearbox"])))
    return out


def walk(a, b, key, diffs, structural):
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            structural.append(f"keys differ under {key}")
        for k in a.keys() & b.keys():
            walk(a[k], b[k], k, diffs, structural)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            structural.append(f"{key}: {len(a)} against {len(b)} entries")
        for x, y in zip(a, b):
            walk(x, y, key, diffs, structural)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        d = abs(a - b)
        if d > diffs.get(key, 0.0):
            diffs[key] = d
    elif a != b:
        structural.append(f"{key}: {a!r} against {b!r}")


def main():
    old, new = sys.argv[1], sys.argv[2]
    worst_t = 0.0
    bad = False
    for name, args, stdin in cases(old):
        a, b = run(old, args, stdin), run(new, args, stdin)
        if a == b:
            print(f"{name}: identical ({len(a)} bytes)")
            continue
        diffs, structural = {}, []
        walk(json.loads(a), json.loads(b), "", diffs, structural)
        t = diffs.get("t", 0.0)
        worst_t = max(worst_t, t)
        bad |= bool(structural) or t > 1e-15
        top = ", ".join(f"{k} {v:.3g}" for k, v in sorted(diffs.items(), key=lambda kv: -kv[1])[:6])
        print(f"{name}: DIFFERS; max |dt| {t:.3g} s; largest: {top}; structural: {structural[:3]}")
    print(f"max impact-time difference over all cases: {worst_t:.3g} s")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
