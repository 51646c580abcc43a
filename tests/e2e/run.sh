#!/usr/bin/env bash
# End-to-end test of the page: serves www/ on a free 127.0.0.1 port and runs every *.test.mjs here against
# it and against the offline file dist/rattlelab.html, in the system Chromium.
# Needs: a prior `bash scripts/build-web.sh`, node ≥ 20, npm (first run only: npm ci), python3.
# Environment: CHROMIUM (default /usr/bin/chromium); E2E_TESTS (default: every *.test.mjs here, e.g.
# E2E_TESTS=product.test.mjs for one file). Screenshots go to tests/e2e/screenshots/.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

for f in www/pkg/rattlelab.js www/pkg/rattlelab_bg.wasm dist/rattlelab.html; do
    if [[ ! -f "$root/$f" ]]; then
        echo "e2e: $f is missing; run: bash scripts/build-web.sh" >&2
        exit 1
    fi
done

cd "$here"
# playwright-core never downloads a browser by itself; this keeps any tool from trying.
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1
if [[ ! -d node_modules/playwright-core ]]; then
    npm ci --no-audit --no-fund
fi

port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()')"
log="$(mktemp)"
python3 -m http.server --bind 127.0.0.1 --directory "$root/www" "$port" >"$log" 2>&1 &
server=$!
cleanup() {
    kill "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
    rm -f "$log"
}
trap cleanup EXIT

for _ in $(seq 1 50); do
    if python3 -c "import socket,sys; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null; then
        break
    fi
    sleep 0.1
done

E2E_SERVED_URL="http://127.0.0.1:$port/" \
E2E_FILE_URL="file://$root/dist/rattlelab.html" \
E2E_SCREENSHOTS="$here/screenshots" \
CHROMIUM="${CHROMIUM:-/usr/bin/chromium}" \
    node --test --test-concurrency=1 --test-reporter=spec ${E2E_TESTS:-*.test.mjs}
