#!/usr/bin/env python3
"""Bundle the rattlelab page into one self-contained HTML file that works from file://.

Chrome refuses to fetch a .wasm or import ES modules from file://, so everything is inlined:
the stylesheet, the wasm-bindgen `--target no-modules` glue (kept in
<script id="rattlelab-bindgen"> so the page can reuse its text for the worker), the .wasm as
base64 (instantiated with initSync), the worker source (run from a blob: URL), app.js,
gearbox.js (the gearbox panel) and analysis.js (the Bifurcation and Regime map tabs; their
worker pools are several blob: workers), optim.js (the Optimisation tab, one blob: worker per
algorithm), state-codec.js and shell.js (links, saved states, exports, read-outs, embed mode).
The Content-Security-Policy is replaced by one that allows exactly what the inlined file needs.

Usage: bundle_offline.py --www www --out dist/rattlelab.html   (after wasm-bindgen into www/pkg)
"""

import argparse
import base64
import json
import sys
from pathlib import Path

# The page's scripts after app.js (which the offline prelude goes before), in load order.
PAGE_SCRIPTS = ["gearbox.js", "analysis.js", "optim.js", "state-codec.js", "shell.js"]

OFFLINE_CSP = (
    "default-src 'self'; "
    "script-src 'self' 'unsafe-inline' 'wasm-unsafe-eval' blob:; "
    "worker-src 'self' blob:; "
    "style-src 'self' 'unsafe-inline'; "
    "img-src 'self' data:; "
    "object-src 'none'; base-uri 'none'; form-action 'none'"
)


def script_text(code: str) -> str:
    """Makes JavaScript safe to place inside a <script> element."""
    return code.replace("</script", "<\\/script").replace("<!--", "<\\!--")


def replace_once(html: str, old: str, new: str, what: str) -> str:
    count = html.count(old)
    if count != 1:
        sys.exit(f"bundle_offline: expected exactly one {what} in index.html, found {count}: {old!r}")
    return html.replace(old, new)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--www", type=Path, default=Path("www"), help="the page's folder")
    parser.add_argument("--out", type=Path, default=Path("dist/rattlelab.html"))
    args = parser.parse_args()
    www: Path = args.www

    try:
        html = (www / "index.html").read_text(encoding="utf-8")
        css = (www / "style.css").read_text(encoding="utf-8")
        app = (www / "app.js").read_text(encoding="utf-8")
        scripts = {name: (www / name).read_text(encoding="utf-8") for name in PAGE_SCRIPTS}
        worker = (www / "worker.js").read_text(encoding="utf-8")
        glue = (www / "pkg" / "rattlelab.js").read_text(encoding="utf-8")
        wasm = (www / "pkg" / "rattlelab_bg.wasm").read_bytes()
        icon = (www / "favicon.svg").read_bytes()
    except FileNotFoundError as e:
        sys.exit(f"bundle_offline: {e.filename} is missing (run wasm-bindgen into {www}/pkg first)")

    start = html.find('<meta http-equiv="Content-Security-Policy"')
    end = html.find(">", start)
    if start < 0 or end < 0:
        sys.exit("bundle_offline: no Content-Security-Policy meta tag in index.html")
    html = (
        html[:start]
        + f'<meta http-equiv="Content-Security-Policy" content="{OFFLINE_CSP}"'
        + html[end:]
    )

    icon_uri = "data:image/svg+xml;base64," + base64.b64encode(icon).decode("ascii")
    html = html.replace('href="favicon.svg"', f'href="{icon_uri}"')
    html = html.replace('src="favicon.svg"', f'src="{icon_uri}"')
    html = replace_once(
        html, '<link rel="stylesheet" href="style.css">', f"<style>\n{css}</style>", "stylesheet link"
    )
    html = replace_once(
        html,
        '<script id="rattlelab-bindgen" src="pkg/rattlelab.js"></script>',
        f'<script id="rattlelab-bindgen">\n{script_text(glue)}\n</script>',
        "wasm-bindgen script",
    )
    offline = (
        "window.RATTLELAB_OFFLINE = {\n"
        f"  workerSource: {script_text(json.dumps(worker))},\n"
        f'  wasmBase64: "{base64.b64encode(wasm).decode("ascii")}"\n'
        "};"
    )
    html = replace_once(
        html,
        '<script src="app.js"></script>',
        f"<script>\n{offline}\n</script>\n  <script>\n{script_text(app)}\n</script>",
        "app script",
    )
    # Every other page script, in the order index.html loads them.
    for name in PAGE_SCRIPTS:
        html = replace_once(
            html,
            f'<script src="{name}"></script>',
            f"<script>\n{script_text(scripts[name])}\n</script>",
            f"{name} script",
        )

    refs = ['src="pkg/', 'href="style.css"', 'src="app.js"', 'src="worker.js"'] + [f'src="{n}"' for n in PAGE_SCRIPTS]
    for leftover in refs:
        if leftover in html:
            sys.exit(f"bundle_offline: a reference to an external file is left: {leftover}")

    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(html, encoding="utf-8")
    print(f"bundle_offline: wrote {args.out} ({len(html) // 1024} KiB, wasm {len(wasm) // 1024} KiB)", file=sys.stderr)


if __name__ == "__main__":
    main()
