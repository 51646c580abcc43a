#!/usr/bin/env bash
# Runs every check and test layer of rattlelab and ends with one line "N passed, M failed".
#   format and lints (native and wasm32), docs, native unit + integration + CLI tests,
#   the wasm build, the page's type check (tsc --checkJs) and unit tests (Node), wasm tests in Node, wasm tests in headless Chromium, the Node package
#   (npm pack and install, declarations against exports, tsc --strict, the Node examples),
#   and the end-to-end page tests (served page and offline file) in headless Chromium.
# Installs what it needs first (scripts/setup.sh --browser). Any failure exits non-zero.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1
export CARGO_TERM_COLOR=never
log_dir=target/test-logs
mkdir -p "$log_dir"
failed_steps=()
passed=0
failed=0

step() { # step NAME COMMAND...: runs a layer, keeps its log, tallies its test counts
  local name=$1; shift
  local log="$log_dir/$name.log"
  printf '\n\033[1m== %s\033[0m\n' "$name"
  "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]}
  # cargo test and wasm-bindgen-test-runner: "test result: ok. N passed; M failed; ..."
  local p f
  p=$(grep -Eo 'test result: [A-Za-z]+\. [0-9]+ passed' "$log" | awk '{s += $4} END {print s + 0}')
  f=$(grep -Eo '[0-9]+ failed;' "$log" | awk '{s += $1} END {print s + 0}')
  # node --test: "# pass N" / "# fail M" (TAP) or "ℹ pass N" / "ℹ fail M" (spec reporter)
  p=$((p + $(grep -E '^(#|ℹ) pass [0-9]+' "$log" | awk '{s += $3} END {print s + 0}')))
  f=$((f + $(grep -E '^(#|ℹ) fail [0-9]+' "$log" | awk '{s += $3} END {print s + 0}')))
  passed=$((passed + p))
  failed=$((failed + f))
  if [ "$rc" != 0 ]; then
    failed_steps+=("$name")
    if [ "$f" = 0 ]; then failed=$((failed + 1)); fi # a step that failed without a count
  fi
}

bash scripts/setup.sh --browser || { echo "setup failed"; echo "0 passed, 1 failed"; exit 1; }

export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner
export WASM_BINDGEN_TEST_TIMEOUT=90
export CHROMEDRIVER=/usr/bin/chromedriver

step fmt cargo fmt --check
step clippy-native cargo clippy --all-targets -- -D warnings
step clippy-wasm32 cargo clippy --target wasm32-unknown-unknown --lib --test wasm_node --test wasm_browser -- -D warnings
step docs env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --lib --quiet
step native-tests cargo test
step wasm-build bash scripts/build-web.sh
step page-types bash tests/page-unit/run.sh types
step page-unit bash tests/page-unit/run.sh unit
step wasm-node-tests cargo test --target wasm32-unknown-unknown --test wasm_node
step wasm-browser-tests cargo test --target wasm32-unknown-unknown --test wasm_browser
step node-package bash tests/node-package/run.sh
step e2e-page bash tests/e2e/run.sh

echo
if [ ${#failed_steps[@]} -gt 0 ]; then
  echo "failed steps: ${failed_steps[*]} (logs in $log_dir/)"
fi
echo "$passed passed, $failed failed"
[ ${#failed_steps[@]} -eq 0 ]
