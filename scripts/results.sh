#!/usr/bin/env bash
# Regenerates every result shown in the README into docs/results/ and docs/figures/:
# simulated dynamic/static pairs (our Tables 4-5) at 181 and 1081 beams, MIT CSAIL relations, Radish keyframe
# logs, the stationary people bags, the figures, and the benchmarks (ratios against PCL ICP in the same run).
# Real data is read from ../shared/data (or $POLARSCAN_SHARED_DATA); parts whose data is absent are skipped.
#
# usage: scripts/results.sh [--no-bench]      (build first: scripts/build.sh; takes about 20 minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/results-common.sh
# Methods: PSM alone, the robust pipeline (+moved: cross-scan detection, removal or restoration), the paper's
# size/gradient targets (psm+INTERP), and PCL's ICP alone, after the moved targets and after the paper's.
all_methods=psm,psm+moved,psm+linear+moved,psm+cartesian+moved,psm+linear,psm+nearest,psm+polynomial,psm+cartesian,icp,icp+moved,icp+linear,icp2d,ndt2d
real_methods=psm,psm+moved,psm+linear+moved,psm+linear,psm+cartesian,icp,icp+moved,icp+linear

# 1. Simulated pairs (our Tables 4-5), 1 cm noise, 200 pairs per set, zero guess: 181 beams over 180 deg (the
# paper's UTM-30LX at 1 deg) and 1081 beams over 270 deg (the full UTM-30LX), seeds 1 and 2. The same pairs
# with the reference implementation's settings (--psm-settings reference) show what Diosi's PSM does.
for sensor in utm30lx-181 utm30lx; do
  beams=$([ "$sensor" = utm30lx ] && echo 1081 || echo 181)
  for seed in 1 2; do
    run "$bin" simulate --out "$work/sim$beams-$seed" --pairs 200 --seed "$seed" --sensor "$sensor" --noise 0.01
    run "$bin" eval --pairs "$work/sim$beams-$seed" --methods "$all_methods" --per-pair "$work/sim$beams-$seed.tsv" \
      >"$out/simulated-$beams-seed$seed.txt"
    run "$bin" eval --pairs "$work/sim$beams-$seed" --methods psm,psm+moved --psm-settings reference \
      >"$out/simulated-$beams-seed$seed-reference-psm.txt"
  done
done
# What each PSM change of issue 7 is worth: the default with one change undone at a time, on the 181-beam sets.
: >"$out/psm-ablation-181.txt"
for variant in "default:" "no restarts:--psm-restart-condition 0" "fixed weights (reference):--psm-robust-scale 0" \
  "orientation search every other iteration (reference):--psm-repeat-orientation 1" \
  "reference range cap:--max-range reference" "reference settings (all of the above):--psm-settings reference"; do
  for seed in 1 2; do
    echo "## seed $seed, ${variant%%:*}" >>"$out/psm-ablation-181.txt"
    # shellcheck disable=SC2086  # the options are words
    run "$bin" eval --pairs "$work/sim181-$seed" --methods psm,psm+moved ${variant#*:} | grep -E "^psm" >>"$out/psm-ablation-181.txt"
  done
done
# the paper's targets with c1 from Appendix A's consistent formula (2.510 deg: 0.0139) instead of the published 0.035
run "$bin" eval --pairs "$work/sim181-1" --methods psm+linear,psm+nearest,psm+polynomial,psm+cartesian,icp+linear \
  --c1 0.0139 >"$out/simulated-181-seed1-c1-appendix.txt"
run "$bin" render --per-pair "$work/sim181-1.tsv" --out "$figs/simulated-181-errors.svg"
# the first office pair (a door and walkers), drawn like Figures 13, 14 and 16
pair=$(awk -F'\t' '$2 == "office" { print $1; exit }' "$work/sim181-1/truth.tsv")
truth=$(awk -F'\t' -v id="$pair" '$1 == id { printf "%s,%s,%s", $3, $4, $5 }' "$work/sim181-1/truth.tsv")
run "$bin" render "$work/sim181-1/${pair}_ref.pcd" "$work/sim181-1/${pair}_cur.pcd" --truth "$truth" \
  --grid 0.5 --out "$figs/simulated-$pair.svg"
# its reference scan restored from the returns the current scan saw through (moved returns in magenta)
run "$bin" restore "$work/sim181-1/${pair}_ref.pcd" "$work/restored.pcd" --targets moved \
  --other "$work/sim181-1/${pair}_cur.pcd" --svg "$figs/simulated-$pair-moved.svg" >"$out/simulated-$pair-moved.txt"

# 2. Bundled MIT CSAIL pairs (in the repository).
run "$bin" render data/mit-csail/pairs/mit-csail_00001_ref.pcd data/mit-csail/pairs/mit-csail_00001_cur.pcd \
  --guess 0.43568,0.00122,0.011634 --truth 0.43568,0.00122,0.01778 --out "$figs/mit-csail_00001.svg"

# 3. Real data from ../shared/data.
if [ -f "$shared/mit-csail/mit-csail_FLASER.clf" ]; then
  run "$bin" eval --log "$shared/mit-csail/mit-csail_FLASER.clf" --relations "$shared/mit-csail/mit-csail.relations" \
    --methods "$real_methods" >"$out/mit-csail-relations.txt"
else
  echo "results: $shared/mit-csail absent, MIT CSAIL relations skipped" >&2
fi
if [ -d "$shared/radish-corrected" ]; then
  : >"$out/radish-keyframes.txt"
  for log in "$shared"/radish-corrected/*-corrected.log.gz; do
    echo "## $(basename "$log")" >>"$out/radish-keyframes.txt"
    run "$bin" eval --keyframes "$log" --methods "$real_methods" >>"$out/radish-keyframes.txt"
    echo >>"$out/radish-keyframes.txt"
  done
else
  echo "results: $shared/radish-corrected absent, keyframe logs skipped" >&2
fi
# Every leg_tracker bag (a scanner standing still while people walk): each scan against the first.
if [ -d "$shared/leg_tracker_people" ]; then
  : >"$out/stationary-bags.txt"
  for bag in "$shared"/leg_tracker_people/*.bag; do
    for topic in /scan /training_scan right_scan /rear_scan; do
      run "$bin" eval --bag "$bag" --topic "$topic" --stationary --methods "$real_methods" >"$work/bag.txt" 2>/dev/null || continue
      { echo "## $(basename "$bag") $topic"; cat "$work/bag.txt"; echo; } >>"$out/stationary-bags.txt"
    done
  done
else
  echo "results: $shared/leg_tracker_people absent, stationary bags skipped" >&2
fi

# 4. SLAM (issue 9): MIT CSAIL on all relations, the choices of docs/slam.md, Radish ATE/RPE and maps.
POLARSCAN="$bin" POLARSCAN_SHARED_DATA="$shared" run bash scripts/slam-results.sh

# 5. Benchmarks (Google Benchmark; ratios against PCL ICP measured in the same run).
if [ "${1:-}" != "--no-bench" ]; then
  for b in psm_bench restoration_bench robust_bench matrix_bench slam_bench python_bench; do
    [ "$b" != python_bench ] || [ -x build/bench/python_bench ] || continue  # only with the Python module
    run "build/bench/$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_color=false |
      sed 's/\x1b\[[0-9;]*m//g' >"$out/$b.txt"  # some of the benches print colour codes regardless
  done
fi
echo "results: written to $out/ and $figs/" >&2
