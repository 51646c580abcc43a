#!/usr/bin/env python3
"""Bundle the rattlelab page into one self-contained HTML file that works from file://.

Chrome refuses to fetch a .wasm or import ES modules from file://, so everything is inlined, in
one bundling step: esbuild (npm, pinned by scripts/build-web.sh) bundles the page's ES-module
graph from www/main.js, and the worker's from www/worker.js (the wasm-bindgen `--target web`
glue included), each into one classic script (`--format=iife`). The page's script goes into the
HTML in place of `<script type="module" src="main.js">` as a prelude that defines
`globalThis.RATTLELAB_OFFLINE = { workerGzip, wasmGzip }`: the worker's bundled source (every
worker is started from a blob: URL of it) and the .wasm, each gzip-compressed and base64-encoded
(www/lib/wasm.js inflates them with the browser's DecompressionStream and compiles the .wasm once),
then inflates the page's own bundle (gzip, base64, in the prelude too) and runs it from a blob:
URL. Compressed, the file is about 40 % of its uncompressed size (`--no-compress` writes the
uncompressed form: `workerSource`, `wasmBase64` and the page script inline). The stylesheet and
the favicon are inlined too, and the Content-Security-Policy is replaced by one that allows
exactly what the inlined file needs.

Usage: bundle_offline.py --esbuild PATH --www www --out dist/rattlelab.html
       (after wasm-bindgen into www/pkg)
"""

import argparse
import base64
import gzip
import json
import subprocess
import sys
from pathlib import Path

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


def bundle(esbuild: str, entry: Path) -> str:
    """The ES-module graph from `entry` as one classic script (esbuild, IIFE)."""
    cmd = [
        esbuild, str(entry), "--bundle", "--format=iife", "--target=es2020", "--charset=utf8",
        "--log-level=warning",
        # import.meta.url is only read on the served page (fetching the .wasm, starting module
        # workers); offline those branches never run.
        "--log-override:empty-import-meta=silent",
    ]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True, encoding="utf-8")
    except FileNotFoundError:
        sys.exit(f"bundle_offline: esbuild not found at {esbuild} (scripts/build-web.sh installs it)")
    except subprocess.CalledProcessError as e:
        sys.exit(f"bundle_offline: esbuild failed on {entry}:\n{e.stderr}")
    if out.stderr.strip():
        print(out.stderr, file=sys.stderr, end="")
    return out.stdout


def gz64(data: bytes) -> str:
    """gzip (level 9, no timestamp: the output depends only on the input) as base64 text."""
    return base64.b64encode(gzip.compress(data, compresslevel=9, mtime=0)).decode("ascii")


# Inflates the page's bundle and runs it from a blob: URL once the document is parsed (what the
# deferred module script did). Without DecompressionStream (not Chromium, Firefox or Safari of
# 2023 or later) it says so in the loading note.
PAGE_LOADER = """
(function () {
  var b64 = globalThis.RATTLELAB_OFFLINE.pageGzip;
  delete globalThis.RATTLELAB_OFFLINE.pageGzip;
  function fail(e) {
    var note = document.getElementById('boot-note');
    if (note) note.textContent = 'This browser cannot open the offline file (' + (e && e.message || e) + '): use a current Chromium, Firefox or Safari.';
  }
  try {
    var bin = atob(b64);
    var bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
    var parsed = new Promise(function (resolve) {
      if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', resolve, { once: true });
      else resolve();
    });
    Promise.all([new Response(stream).text(), parsed]).then(function (r) {
      var s = document.createElement('script');
      s.src = URL.createObjectURL(new Blob([r[0]], { type: 'text/javascript' }));
      document.body.appendChild(s);
    }).catch(fail);
  } catch (e) {
    fail(e);
  }
})();
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--esbuild", required=True, help="the esbuild executable")
    parser.add_argument("--www", type=Path, default=Path("www"), help="the page's folder")
    parser.add_argument("--out", type=Path, default=Path("dist/rattlelab.html"))
    parser.add_argument("--no-compress", action="store_true",
                        help="inline the .wasm, the worker and the page uncompressed")
    args = parser.parse_args()
    www: Path = args.www

    try:
        html = (www / "index.html").read_text(encoding="utf-8")
        css = (www / "style.css").read_text(encoding="utf-8")
        wasm = (www / "pkg" / "rattlelab_bg.wasm").read_bytes()
        (www / "pkg" / "rattlelab.js").stat()
        icon = (www / "favicon.svg").read_bytes()
    except FileNotFoundError as e:
        sys.exit(f"bundle_offline: {e.filename} is missing (run wasm-bindgen into {www}/pkg first)")

    page = bundle(args.esbuild, www / "main.js")
    worker = bundle(args.esbuild, www / "worker.js")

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
    if args.no_compress:
        offline = (
            "globalThis.RATTLELAB_OFFLINE = {\n"
            f"  workerSource: {json.dumps(worker)},\n"
            f'  wasmBase64: "{base64.b64encode(wasm).decode("ascii")}"\n'
            "};"
        )
        scripts = f"<script>\n{script_text(offline)}\n</script>\n  <script>\n{script_text(page)}\n</script>"
    else:
        offline = (
            "globalThis.RATTLELAB_OFFLINE = {\n"
            f'  workerGzip: "{gz64(worker.encode("utf-8"))}",\n'
            f'  wasmGzip: "{gz64(wasm)}",\n'
            f'  pageGzip: "{gz64(page.encode("utf-8"))}"\n'
            "};"
        )
        scripts = f"<script>\n{script_text(offline)}\n{script_text(PAGE_LOADER)}\n</script>"
    html = replace_once(
        html,
        '<script type="module" src="main.js"></script>',
        scripts,
        "page module script",
    )

    for leftover in ['src="pkg/', 'href="style.css"', 'src="main.js"', 'type="module"']:
        if leftover in html:
            sys.exit(f"bundle_offline: a reference to an external file is left: {leftover}")

    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(html, encoding="utf-8")
    print(f"bundle_offline: wrote {args.out} ({len(html) // 1024} KiB, wasm {len(wasm) // 1024} KiB)", file=sys.stderr)


if __name__ == "__main__":
    main()
