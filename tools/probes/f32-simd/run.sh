#!/bin/sh
# Reproduces the tables of docs/performance.md, "rapier3d (f32) and SIMD width: measured" (issue 27, item 3).
# Four builds' worth of compiling on first use (pedimpact for the dump, unless ../../../target has it; the
# probe twice: rapier3d and rapier3d-f64 at the default x86-64 target and at x86-64-v3). Not part of CI.
#   REPS: timing sweeps per engine per round (default 5); two rounds, the two binaries alternating.
set -eu
cd "$(dirname "$0")"
REPS=${REPS:-5}
OUT=target/probe
mkdir -p "$OUT"
# 1. pedimpact's compiled runs, their closed forms, pedimpact's own results and CPU (3 sweeps each).
CARGO_TARGET_DIR=${DUMP_TARGET:-../../../target} nice -n 10 cargo run --release --locked \
    --no-default-features --features dump --bin dump -- "$OUT/input.json" 3
# 2. The probe at the default target (x86-64: SSE2, 128-bit) and at x86-64-v3 (AVX2, FMA: 256-bit),
#    rapier3d (f32) there with its 8-lane `simd8` feature.
nice -n 10 cargo build --release --locked
RUSTFLAGS="-C target-cpu=x86-64-v3" CARGO_TARGET_DIR=target/x86-64-v3 nice -n 10 cargo build --release \
    --locked --features simd8
# 3. Accuracy passes, then timing sweeps, the two binaries alternating.
rm -f "$OUT/records.jsonl"
for mode in all timing; do
    nice -n 10 target/release/f32-simd-probe run "$OUT/input.json" "$OUT/records.jsonl" x86-64 "$REPS" $mode
    nice -n 10 target/x86-64-v3/release/f32-simd-probe run "$OUT/input.json" "$OUT/records.jsonl" \
        x86-64-v3 "$REPS" $mode
done
target/release/f32-simd-probe summarize "$OUT/input.json" "$OUT/records.jsonl" | tee "$OUT/summary.md"
