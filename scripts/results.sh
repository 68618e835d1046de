#!/usr/bin/env bash
# Regenerates every result shown in the README into docs/results/ and docs/figures/:
# simulated dynamic/static pairs (our Tables 4-5), MIT CSAIL relations, Radish keyframe logs, the
# stationary people bag, the figures, and the benchmarks (ratios against PCL ICP in the same run).
# Real data is read from ../shared/data (or $POLARSCAN_SHARED_DATA); parts whose data is absent are skipped.
#
# usage: scripts/results.sh [--no-bench]      (build first: scripts/build.sh; takes about 10 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${POLARSCAN:-build/apps/polarscan}"
shared="${POLARSCAN_SHARED_DATA:-../shared/data}"
out=docs/results
figs=docs/figures
mkdir -p "$out" "$figs"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
all_methods=psm,psm+linear,psm+nearest,psm+polynomial,psm+cartesian,icp,icp+linear,icp2d,icp2d+linear,ndt2d,ndt2d+linear
run() { echo "+ $*" >&2; "$@"; }

# 1. Simulated pairs, 181 beams over 180 deg (the paper's UTM-30LX at 1 deg), 1 cm noise, seed 1 and 2.
for seed in 1 2; do
  run "$bin" simulate --out "$work/sim$seed" --pairs 200 --seed "$seed" --sensor utm30lx-181 --noise 0.01
  run "$bin" eval --pairs "$work/sim$seed" --methods "$all_methods" --per-pair "$work/sim$seed.tsv" \
    >"$out/simulated-181-seed$seed.txt"
done
# the same with c1 from Appendix A's consistent formula (2.510 deg: 0.0139) instead of the published 0.035
run "$bin" eval --pairs "$work/sim1" --methods psm,psm+linear,psm+nearest,psm+polynomial,psm+cartesian,icp,icp+linear \
  --c1 0.0139 >"$out/simulated-181-seed1-c1-appendix.txt"
run "$bin" render --per-pair "$work/sim1.tsv" --out "$figs/simulated-181-errors.svg"
# the first office pair (a door and walkers), drawn like Figures 13, 14 and 16
pair=$(awk -F'\t' '$2 == "office" { print $1; exit }' "$work/sim1/truth.tsv")
truth=$(awk -F'\t' -v id="$pair" '$1 == id { printf "%s,%s,%s", $3, $4, $5 }' "$work/sim1/truth.tsv")
run "$bin" render "$work/sim1/${pair}_ref.pcd" "$work/sim1/${pair}_cur.pcd" --truth "$truth" \
  --grid 0.5 --out "$figs/simulated-$pair.svg"

# 2. Bundled MIT CSAIL pairs (in the repository).
run "$bin" render data/mit-csail/pairs/mit-csail_00001_ref.pcd data/mit-csail/pairs/mit-csail_00001_cur.pcd \
  --guess 0.43568,0.00122,0.011634 --truth 0.43568,0.00122,0.01778 --out "$figs/mit-csail_00001.svg"

# 3. Real data from ../shared/data.
if [ -f "$shared/mit-csail/mit-csail_FLASER.clf" ]; then
  run "$bin" eval --log "$shared/mit-csail/mit-csail_FLASER.clf" --relations "$shared/mit-csail/mit-csail.relations" \
    --methods "$all_methods" >"$out/mit-csail-relations.txt"
else
  echo "results: $shared/mit-csail absent, MIT CSAIL relations skipped" >&2
fi
if [ -d "$shared/radish-corrected" ]; then
  : >"$out/radish-keyframes.txt"
  for log in "$shared"/radish-corrected/*-corrected.log.gz; do
    echo "## $(basename "$log")" >>"$out/radish-keyframes.txt"
    run "$bin" eval --keyframes "$log" --methods psm,psm+linear,psm+cartesian,icp,icp+linear >>"$out/radish-keyframes.txt"
    echo >>"$out/radish-keyframes.txt"
  done
else
  echo "results: $shared/radish-corrected absent, keyframe logs skipped" >&2
fi
bag="$shared/leg_tracker_people/demo_stationary_simple_environment.bag"
if [ -f "$bag" ]; then
  run "$bin" eval --bag "$bag" --topic /scan --stationary --methods "$all_methods" >"$out/stationary-bag.txt"
else
  echo "results: $bag absent, stationary bag skipped" >&2
fi

# 4. Benchmarks (Google Benchmark; ratios against PCL ICP measured in the same run).
if [ "${1:-}" != "--no-bench" ]; then
  for b in psm_bench restoration_bench matrix_bench; do
    run "build/bench/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_color=false |
      sed 's/\x1b\[[0-9;]*m//g' >"$out/$b.txt"  # some of the benches print colour codes regardless
  done
fi
echo "results: written to $out/ and $figs/" >&2
