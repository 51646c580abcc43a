#!/usr/bin/env bash
# Runs every cargo-fuzz target for SECONDS (default 180) each, seeded with the shipped presets,
# and prints libFuzzer's last status line per target. Needs a nightly toolchain and cargo-fuzz
# (`cargo install cargo-fuzz`). Usage: fuzz/run.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")"
secs="${1:-180}"
seed() { # seed TARGET PREFIX_BYTE FILE...: copy presets (with a selector byte) into the corpus
    local t="$1" p="$2"; shift 2
    mkdir -p "corpus/$t"
    for f in "$@"; do
        { [ -n "$p" ] && printf "\\x$p"; cat "$f"; } > "corpus/$t/seed-$(basename "$f")-$p"
    done
}
seed scenario "" ../scenarios/table1.json
seed gearbox "" ../scenarios/table2-gearbox.json
seed documents 00 ../scenarios/sweep-*.json
seed documents 02 ../scenarios/optimize-table2.json
for t in scenario gearbox documents; do
    echo "== $t"
    cargo +nightly fuzz run -O "$t" -- -max_total_time="$secs" -print_final_stats=1 2>&1 \
        | grep -E '^(#[0-9]+ +DONE|Done [0-9]+ runs|stat::number_of_executed_units|==[0-9]+== ERROR|SUMMARY|thread .* panicked)' || true
done
