#!/usr/bin/env bash
# The Node package layer: pkg/node as an npm package (package.json from Cargo.toml, exactly the
# listed files shipped, installs with no registry from the tarball and from the folder path,
# require/import run Table 1 with physics checks), the declarations against the exports and
# against the objects the exports really return, TypeScript (tsc --strict) on the typed example,
# and both Node examples run through the package. Needs: a prior `bash scripts/build-web.sh`, node ≥ 18, npm; the first run (or a
# changed examples/package-lock.json) runs `npm ci` in examples/, which needs the npm registry
# or its cache. About 30 s warm.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

for f in pkg/node/package.json pkg/node/rattlelab.js pkg/node/rattlelab_bg.wasm pkg/node/rattlelab.d.ts; do
    if [[ ! -f "$root/$f" ]]; then
        echo "node-package: $f is missing; run: bash scripts/build-web.sh" >&2
        exit 1
    fi
done

cd "$root/examples"
# npm keeps a copy of the installed lock in node_modules/.package-lock.json: reinstall when the
# committed lock is newer or the link to pkg/node is gone.
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json \
      || ! -f node_modules/rattlelab/package.json ]]; then
    npm ci --no-audit --no-fund --prefer-offline
fi

cd "$here"
node --test --test-reporter=spec package.test.mjs exports.test.mjs shapes.test.mjs typescript.test.mjs example.test.mjs \
    long-runs.test.mjs edge.test.mjs noise-fit.test.mjs orbits.test.mjs runup.test.mjs batch.test.mjs
