#!/usr/bin/env bash
# The SLAM part of scripts/results.sh (issue 9): MIT CSAIL (bundled whole log) on all 1172 relations for the
# log's odometry, PSM odometry and SLAM, and the choices of docs/slam.md one at a time; the eight Radish
# keyframe logs (../shared/data or $POLARSCAN_SHARED_DATA): ATE, RPE and map consistency against GMapping's
# corrected poses for the log's odometry, PSM odometry and SLAM, our map beside GMapping's
# (docs/figures/slam-<log>.png, slam-<log>-gmapping.png), and SLAM with psm, psm+moved and psm+linear+moved on
# the crowded acapulco and edmonton (docs/figures/slam-<log>-<matcher>.png, the paper's Fig. 17).
#
# usage: scripts/slam-results.sh    (build first: scripts/build.sh; about 15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/results-common.sh
log=data/mit-csail/mit-csail_FLASER.clf.gz
relations=data/mit-csail/mit-csail.relations

# 1. MIT CSAIL, all relations: the main job, then one choice changed at a time.
OUT="$work/mit" POLARSCAN="$bin" run bash scripts/slam-main-job.sh >"$out/slam-mit-csail.txt"
cp "$work/mit/map.png" "$figs/slam-mit-csail.png"
cp "$work/mit/map.svg" "$figs/slam-mit-csail.svg"
{
  echo "# MIT CSAIL, all 1172 relations: SLAM with one choice changed at a time (docs/slam.md)"
  printf "%-34s %10s %10s %10s %10s  %s\n" variant mean_t_cm std_t_cm mean_r_deg std_r_deg "slam time"
  for variant in "default:" "no odometry fusion:--no-odometry-fusion" "keyframe distance 0.2 m:--keyframe-distance 0.2" \
    "keyframe distance 0.5 m:--keyframe-distance 0.5" "keyframe angle 5 deg:--keyframe-angle 5" \
    "keyframe angle 20 deg:--keyframe-angle 20" "search radius 1 m:--search-radius 1" "search radius 4 m:--search-radius 4" \
    "max candidates 2:--max-candidates 2" "max candidates 10:--max-candidates 10" \
    "match outlier gate 9.21:--match-outlier-gate 9.21" "never outvote a match:--match-outlier-gate inf" \
    "no online noise scale:--no-noise-scale" \
    "odometry noise x0.4:--odometry-noise 0.002,0.008,0.4,0.04" "odometry noise x2.5:--odometry-noise 0.0125,0.05,2.5,0.25" \
    "matcher psm+moved:--matcher psm+moved" "matcher psm+linear+moved:--matcher psm+linear+moved" \
    "no refinement (PSM alone):--refine-keyframes 0" "refinement keyframes 1:--refine-keyframes 1" \
    "refinement keyframes 10:--refine-keyframes 10" "no deskewing:--scan-timing 0,0" \
    "no refinement, no deskewing:--refine-keyframes 0 --scan-timing 0,0"; do
    options=${variant#*:}
    # The main job's sensor timing (scripts/slam-main-job.sh) unless the variant sets its own.
    case "$options" in *--scan-timing*) ;; *) options="$options --scan-timing 6.67,13.33" ;; esac
    # shellcheck disable=SC2086  # the options are words
    time=$("$bin" slam "$log" --out "$work/variant" $options | awk '$1 == "time" { print $2 " s" }')
    "$bin" eval --trajectory "$work/variant/trajectory.tsv" --relations "$relations" |
      awk -v name="${variant%%:*}" -v time="$time" '$1 == "relations" { printf "%-34s %10s %10s %10s %10s  %s\n", name, $3, $4, $6, $7, time }'
  done
} >"$out/slam-mit-csail-choices.txt"

# 2. Radish: every GMapping-corrected keyframe log. ATE and RPE against GMapping's corrected poses, the map
# consistency of our poses and of GMapping's on the same scans, and both maps with the same grid writer
# (docs/figures/slam-<log>.png, slam-<log>-gmapping.png); then the paper's Fig. 17 matchers on the crowded
# acapulco and edmonton, and the outlier gate sweep.
if [ -d "$shared/radish-corrected" ]; then
  {
    echo "# Radish keyframe logs: ATE (after rigid alignment) and RPE (consecutive keyframes) against GMapping's corrected"
    echo "# poses; consistency: mean distance [mm] of each keyframe's returns to its 3 + 3 neighbours' lines (matched %)"
    printf "%-18s %-22s %10s %10s %10s %14s %14s %10s %8s\n" log trajectory ate_rmse_m rpe_t_cm rpe_r_deg consistency_mm gmapping_mm closures time_s
    for name in acapulco belgioioso csail edmonton fhw freiburg-campus infinite-corridor orebro; do
      kf="$shared/radish-corrected/$name-corrected.log.gz"
      row() {  # label trajectory closures time
        "$bin" eval --trajectory "$2" --keyframes "$kf" --consistency "$kf" |
          awk -v lg="$name" -v t="$1" -v c="$3" -v s="$4" '
            $1 == "ate_rmse_m" { ate = $2 } $1 == "rpe" { rt = $3; rr = $6 }
            $1 == "trajectory" && NF == 7 { ours = sprintf("%.2f (%s%%)", $3, $4) }
            $1 == "reference" && NF == 7 { ref = sprintf("%.2f (%s%%)", $3, $4) }
            END { printf "%-18s %-22s %10.3f %10s %10s %14s %14s %10s %8s\n", lg, t, ate, rt, rr, ours, ref, c, s }'
      }
      "$bin" odometry --keyframes "$kf" --matcher psm+moved --out "$work/$name-odo" --quiet
      [ -f "$work/$name-odo/log_odometry.tsv" ] && row "log odometry" "$work/$name-odo/log_odometry.tsv" - -
      row "odometry psm+moved" "$work/$name-odo/trajectory.tsv" - -
      summary=$("$bin" slam --keyframes "$kf" --matcher psm+moved --reference-map --out "$work/$name")
      closures=$(echo "$summary" | awk '$1 == "closures" { print $2 }')
      seconds=$(echo "$summary" | awk '$1 == "time" { print $2 }')
      row "slam psm+moved" "$work/$name/trajectory.tsv" "$closures" "$seconds"
      cp "$work/$name/map.png" "$figs/slam-$name.png"
      cp "$work/$name/reference_map.png" "$figs/slam-$name-gmapping.png"
    done
    echo
    echo "# Fig. 17: SLAM on the crowded logs with each matcher"
    printf "%-18s %-22s %10s %10s %10s\n" log trajectory ate_rmse_m rpe_t_cm rpe_r_deg
    for name in acapulco edmonton; do
      kf="$shared/radish-corrected/$name-corrected.log.gz"
      for matcher in psm psm+moved psm+linear+moved; do
        "$bin" slam --keyframes "$kf" --matcher "$matcher" --out "$work/$name-$matcher" --quiet
        "$bin" eval --trajectory "$work/$name-$matcher/trajectory.tsv" --keyframes "$kf" |
          awk -v lg="$name" -v t="slam $matcher" '$1 == "ate_rmse_m" { ate = $2 } $1 == "rpe" { printf "%-18s %-22s %10.3f %10s %10s\n", lg, t, ate, $3, $6 }'
        cp "$work/$name-$matcher/map.png" "$figs/slam-$name-$matcher.png"
      done
    done
    echo
    echo "# Run-to-run spread: SLAM ATE [m] over five runs whose odometry noise model differs by 1e-7 relative"
    echo "# (--odometry-noise 0.00500000K,0.02,1,0.1, K = 0..4): which closures land is a coin, so one run is one sample"
    printf "%-18s %-22s %8s %8s %8s  %s\n" log trajectory median min max runs
    for name in acapulco belgioioso csail edmonton fhw freiburg-campus infinite-corridor orebro; do
      kf="$shared/radish-corrected/$name-corrected.log.gz"
      for variant in "slam psm+moved:" "without map fallback:--no-map-fallback"; do
        ates=""
        for k in 0 1 2 3 4; do
          # shellcheck disable=SC2086  # the options are words
          "$bin" slam --keyframes "$kf" --matcher psm+moved --odometry-noise "0.00500000$k,0.02,1,0.1" ${variant#*:} \
            --out "$work/$name-spread" --quiet
          ates="$ates $("$bin" eval --trajectory "$work/$name-spread/trajectory.tsv" --keyframes "$kf" | awk '$1 == "ate_rmse_m" { print $2 }')"
        done
        echo "$ates" | tr ' ' '\n' | grep . | sort -g | awk -v lg="$name" -v t="${variant%%:*}" -v all="$ates" '
          { v[NR] = $1 } END { printf "%-18s %-22s %8.3f %8.3f %8.3f %s\n", lg, t, v[3], v[1], v[5], all }'
      done
    done
  } >"$out/slam-radish.txt"
else
  echo "slam-results: $shared/radish-corrected absent, Radish skipped" >&2
fi
# 3. The keyframe pairs of every Radish log: PSM and the robust pipeline with and without the wide basin
# (psm+wide: the correlative search around the odometry guess, then PSM) and the point-to-line refinement
# (+refine: from the match and from the guess, against the reference scan's lines), after saturation
# detection.
if [ -d "$shared/radish-corrected" ]; then
  for name in acapulco belgioioso csail edmonton fhw freiburg-campus infinite-corridor orebro; do
    echo "## $name"
    "$bin" eval --keyframes "$shared/radish-corrected/$name-corrected.log.gz" --methods psm,psm+wide,psm+moved,psm+wide+moved,psm+refine,psm+wide+refine,psm+wide+refine+moved |
      grep -E "^#|^method|all "
    echo
  done >"$out/radish-keyframes-wide.txt"
fi
echo "slam-results: written to $out/slam-*.txt and $figs/slam-*.png" >&2
