#!/usr/bin/env bash
# Builds the web and Node packages of rattlelab:
#   www/pkg/          wasm-bindgen --target web (an ES module), imported by the page's modules
#                     (www/lib/wasm.js) and its module worker (www/worker.js) when served over http
#   pkg/node/         the npm package `rattlelab`: wasm-bindgen --target nodejs (CommonJS) plus
#                     package.json (version from Cargo.toml) and the hand-written rattlelab.d.ts
#                     (packaging/node/); `npm install /path/to/pkg/node` installs it
#   dist/rattlelab.html  one self-contained file (CSS, the page's modules and the worker bundled
#                     by esbuild, the .wasm as base64) that works from file:// with no server
# Idempotent; safe to rerun. Needs: cargo with the wasm32-unknown-unknown target, wasm-bindgen
# (same version as the crate in Cargo.lock), python3, npm (esbuild for the offline file, and the
# optional wasm-opt step; both installed once under target/tools).
#
# Environment:
#   RATTLELAB_WASM_OPT=0   skip wasm-opt (default 1: install npm binaryen@132 under
#                          target/tools once, then run wasm-opt -Oz; skipped with a warning when
#                          it cannot be installed)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

target_dir="${CARGO_TARGET_DIR:-$root/target}"
wasm_in="$target_dir/wasm32-unknown-unknown/release/rattlelab.wasm"
binaryen_version="132.0.0"
tools="$target_dir/tools/binaryen-$binaryen_version"
esbuild_version="0.25.12"
esbuild_tools="$target_dir/tools/esbuild-$esbuild_version"

step() { printf '==> %s\n' "$*" >&2; }

# The CLI must match the crate exactly, or the generated glue does not fit the .wasm.
lock_version="$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)"
cli_version="$(wasm-bindgen --version | awk '{print $2}')"
if [[ -z "$lock_version" || "$lock_version" != "$cli_version" ]]; then
    echo "build-web: wasm-bindgen CLI $cli_version does not match the crate ($lock_version) in Cargo.lock;" >&2
    echo "           install it with: cargo install wasm-bindgen-cli --version $lock_version" >&2
    exit 1
fi

step "cargo build --release --lib --target wasm32-unknown-unknown"
cargo build --release --lib --target wasm32-unknown-unknown

step "wasm-bindgen (web → www/pkg, nodejs → pkg/node)"
rm -rf www/pkg pkg/node
wasm-bindgen "$wasm_in" --target web --out-dir www/pkg
wasm-bindgen "$wasm_in" --target nodejs --out-dir pkg/node

step "packaging pkg/node (package.json, typed rattlelab.d.ts)"
python3 packaging/node/write_package.py --cargo Cargo.toml --out pkg/node

if [[ "${RATTLELAB_WASM_OPT:-1}" != "0" ]]; then
    wasm_opt="$tools/node_modules/.bin/wasm-opt"
    if [[ ! -x "$wasm_opt" ]]; then
        step "installing npm binaryen@$binaryen_version under ${tools#"$root"/} (not Debian's binaryen: its output breaks in Chromium)"
        mkdir -p "$tools"
        npm install --silent --no-audit --no-fund --prefix "$tools" "binaryen@$binaryen_version" >&2 \
            || echo "build-web: warning: could not install binaryen; continuing without wasm-opt" >&2
    fi
    if [[ -x "$wasm_opt" ]]; then
        # The features rustc enables by default for wasm32-unknown-unknown.
        features=(--enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext
                  --enable-mutable-globals --enable-reference-types --enable-multivalue)
        for f in www/pkg/rattlelab_bg.wasm pkg/node/rattlelab_bg.wasm; do
            step "wasm-opt -Oz $f"
            "$wasm_opt" -Oz "${features[@]}" "$f" -o "$f.opt"
            mv "$f.opt" "$f"
        done
    fi
fi

esbuild="$esbuild_tools/node_modules/.bin/esbuild"
if [[ ! -x "$esbuild" ]]; then
    step "installing npm esbuild@$esbuild_version under ${esbuild_tools#"$root"/} (bundles the offline file)"
    mkdir -p "$esbuild_tools"
    npm install --silent --no-audit --no-fund --prefix "$esbuild_tools" "esbuild@$esbuild_version" >&2
fi

step "bundling dist/rattlelab.html (esbuild: the page's ES modules and the worker)"
mkdir -p dist
python3 scripts/bundle_offline.py --esbuild "$esbuild" --www www --out dist/rattlelab.html

ls -l www/pkg/rattlelab_bg.wasm pkg/node/rattlelab_bg.wasm dist/rattlelab.html >&2
