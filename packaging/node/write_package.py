#!/usr/bin/env python3
"""Turns wasm-bindgen's `--target nodejs` output into the npm package `rattlelab`.

    python3 packaging/node/write_package.py [--cargo Cargo.toml] [--out pkg/node]

Writes OUT/package.json (name, version, description and license read from Cargo.toml's
[package], so the package never drifts from the crate), replaces wasm-bindgen's rattlelab.d.ts
(`any` for every object result) with the hand-written packaging/node/rattlelab.d.ts, copies
packaging/node/README.md, and removes rattlelab_bg.wasm.d.ts (the raw wasm exports, for
bundlers; not shipped). `files` in package.json lists exactly what `npm pack` ships.
"""

import argparse
import json
import shutil
import sys
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
# What the package ships (npm adds package.json itself). tests/node-package checks that
# `npm pack` ships exactly these and that each exists.
FILES = ["rattlelab.js", "rattlelab_bg.wasm", "rattlelab.d.ts", "README.md"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cargo", default="Cargo.toml", type=Path)
    ap.add_argument("--out", default="pkg/node", type=Path)
    args = ap.parse_args()

    crate = tomllib.loads(args.cargo.read_text(encoding="utf-8"))["package"]
    package = {
        "name": crate["name"],
        "version": crate["version"],
        "description": crate["description"],
        "license": crate["license"],
        "type": "commonjs",
        "main": "rattlelab.js",
        "types": "rattlelab.d.ts",
        "files": FILES,
        "engines": {"node": ">=18"},
    }
    out = args.out
    if not (out / "rattlelab.js").is_file():
        print(f"write_package: {out}/rattlelab.js missing; run wasm-bindgen --target nodejs first",
              file=sys.stderr)
        return 1
    shutil.copyfile(HERE / "rattlelab.d.ts", out / "rattlelab.d.ts")
    shutil.copyfile(HERE / "README.md", out / "README.md")
    (out / "rattlelab_bg.wasm.d.ts").unlink(missing_ok=True)
    (out / "package.json").write_text(json.dumps(package, indent=2) + "\n", encoding="utf-8")
    missing = [f for f in FILES if not (out / f).is_file()]
    if missing:
        print(f"write_package: {out} lacks {', '.join(missing)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
