#!/bin/sh
# Reproduces the tables of docs/performance.md, "rapier3d (f32) and SIMD width: measured" (issue 27, item 3).
# Four builds on first use (pedimpact for the dump, unless ../../../target has it; the probe three times:
# rapier3d and rapier3d-f64 at the default x86-64 target and twice at x86-64-v3). Not part of CI.
#   REPS: timing sweeps per engine per round (default 5); two rounds, the two binaries alternating.
#   CALLGRIND=1: also count instructions (valgrind's callgrind, the run alone) of three landings (20°, 45°,
#   70°) per variant; about 8 minutes more.
set -eu
cd "$(dirname "$0")"
REPS=${REPS:-5}
OUT=target/probe
mkdir -p "$OUT"
# 1. pedimpact's compiled runs, their closed forms, pedimpact's own results and CPU (3 sweeps each).
CARGO_TARGET_DIR=${DUMP_TARGET:-../../../target} nice -n 10 cargo run --release --locked \
    --no-default-features --features dump --bin dump -- "$OUT/input.json" 3
# 2. The probe at the default target (x86-64: SSE2, 128-bit) and twice at x86-64-v3 (AVX2, FMA: 256-bit):
#    rapier3d (f32) there with its 8-lane `simd8` feature, and without it (4 lanes) to tell the lanes from
#    the flags.
# The default x86-64 target: the empty RUSTFLAGS overrides the repository's .cargo/config.toml (x86-64-v3).
RUSTFLAGS= nice -n 10 cargo build --release --locked
RUSTFLAGS="-C target-cpu=x86-64-v3" CARGO_TARGET_DIR=target/x86-64-v3 nice -n 10 cargo build --release \
    --locked --features simd8
RUSTFLAGS="-C target-cpu=x86-64-v3" CARGO_TARGET_DIR=target/x86-64-v3-x4 nice -n 10 cargo build --release \
    --locked
# 3. Accuracy passes, then timing sweeps, the three binaries in turn, twice.
BUILDS="release:x86-64 x86-64-v3/release:x86-64-v3 x86-64-v3-x4/release:x86-64-v3-no-simd8"
rm -f "$OUT/records.jsonl"
for mode in all timing; do
    for build in $BUILDS; do
        nice -n 10 target/${build%%:*}/f32-simd-probe run "$OUT/input.json" "$OUT/records.jsonl" \
            ${build##*:} "$REPS" $mode
    done
done
target/release/f32-simd-probe summarize "$OUT/input.json" "$OUT/records.jsonl" | tee "$OUT/summary.md"
if [ "${CALLGRIND:-0}" = 1 ]; then
    {
        echo
        echo "Instructions (callgrind, scene::simulate only) of the 20°, 45° and 70° landings:"
        echo
        echo "| variant | launch | simulated (s) | instructions | instructions per simulated s |"
        echo "|---|---|---|---|---|"
        for build in $BUILDS; do
            dir=${build%%:*}
            label=${build##*:}
            for engine in f64 f32; do
                irs=0
                sims=0
                for index in 3 8 13; do
                    cg="$OUT/callgrind.$label.$engine.$index"
                    line=$(nice -n 10 valgrind --tool=callgrind --toggle-collect='*scene::simulate*' \
                        --callgrind-out-file="$cg" target/$dir/f32-simd-probe one "$OUT/input.json" $engine \
                        $index 2>/dev/null)
                    ir=$(sed -n 's/^summary: //p' "$cg")
                    sim=$(echo "$line" | sed -n 's/.* steps, \([0-9.]*\) s simulated.*/\1/p')
                    name=$(echo "$line" | cut -d' ' -f1-2)
                    per=$(awk -v i="$ir" -v s="$sim" 'BEGIN { printf "%.3f G", i / s / 1e9 }')
                    echo "| $name ($label) | $((5 * (index + 1)))° | $sim | $ir | $per |"
                    irs=$(awk -v a="$irs" -v b="$ir" 'BEGIN { printf "%.0f", a + b }')
                    sims=$(awk -v a="$sims" -v b="$sim" 'BEGIN { printf "%.4f", a + b }')
                done
                per=$(awk -v i="$irs" -v s="$sims" 'BEGIN { printf "%.4f G", i / s / 1e9 }')
                echo "| **$name ($label)** | **the three** | $sims | $irs | **$per** |"
            done
        done
    } | tee "$OUT/callgrind.md"
fi
