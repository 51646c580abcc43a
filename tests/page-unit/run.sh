#!/usr/bin/env bash
# Checks of the page's own code (www/), in Node:
#   run.sh types   tsc --noEmit --checkJs of every www module (`// @ts-check` in each) against the
#                  hand-written declarations of the wasm exports (packaging/node/rattlelab.d.ts),
#                  in strict mode (tsconfig.json)
#   run.sh unit    node --test of the pure page logic: state codec, units, messages from error
#                  details, CSV, the harmonics table, the panel declaration and worker protocol,
#                  the job runner (with a stand-in Worker)
#   run.sh         both
# The first run (or a changed package-lock.json) runs `npm ci` here: typescript, pinned exactly
# as in examples/ (5.9.3).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
cd "$here"
what="${1:-all}"

# Both need the glue module www/lib/wasm.js imports (its types; the job runner's test loads it).
if [[ ! -f "$root/www/pkg/rattlelab.js" ]]; then
    echo "page-unit: www/pkg/rattlelab.js is missing; run: bash scripts/build-web.sh" >&2
    exit 1
fi
if [[ "$what" == types || "$what" == all ]]; then
    if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
        npm ci --no-audit --no-fund --prefer-offline
    fi
    node_modules/.bin/tsc -p tsconfig.json
    echo "page-types: tsc --checkJs found no error in www/"
fi
if [[ "$what" == unit || "$what" == all ]]; then
    node --test --test-reporter=spec ./*.test.mjs
fi
