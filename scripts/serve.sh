#!/usr/bin/env bash
# Builds everything (native CLI, wasm page, Node package, offline single-file page) and serves
# the page on 127.0.0.1. Usage: scripts/serve.sh [PORT]   (default 8080)
set -euo pipefail
cd "$(dirname "$0")/.."
port="${1:-${PORT:-8080}}"
bash scripts/setup.sh
cargo build --release --bin rattlelab
bash scripts/build-web.sh
echo
echo "  native CLI:    target/release/rattlelab"
echo "  Node package:  pkg/node/ (examples/node-simulate.mjs)"
echo "  offline page:  file://$PWD/dist/rattlelab.html"
echo "  serving:       http://127.0.0.1:$port/"
echo
exec python3 -m http.server --bind 127.0.0.1 --directory www "$port"
