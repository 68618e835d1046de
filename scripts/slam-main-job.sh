#!/usr/bin/env bash
# The SLAM step of the README's main job: the whole MIT CSAIL log bundled in data/ (1988 scans, gzipped) through
# `polarscan odometry` and `polarscan slam`, then the Kuemmerle relation metric on all 1172 relations for the
# log's odometry, PSM odometry and SLAM. Writes the map to $OUT (default build/slam-mit-csail/: map.pgm,
# map.yaml, map.png, map.svg, trajectory.tsv, trajectory.tum).
#
# usage: scripts/slam-main-job.sh    (build first: scripts/build.sh; the binary is build/apps/polarscan or $POLARSCAN)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${POLARSCAN:-build/apps/polarscan}"
out="${OUT:-build/slam-mit-csail}"
log=data/mit-csail/mit-csail_FLASER.clf.gz
relations=data/mit-csail/mit-csail.relations
# The log's SICK LMS200 at 0.5 deg is interlaced: a 6.67 ms sweep, the odd beams one mirror turn (13.33 ms)
# after the even ones; the returns are deskewed with the sensor's velocity (docs/slam.md).
timing="--scan-timing 6.67,13.33"
if [ ! -x "$bin" ]; then
  echo "slam-main-job: $bin not found; build it first with scripts/build.sh" >&2
  exit 2
fi
echo "SLAM on the whole MIT CSAIL log (data by Cyrill Stachniss; relations by Kuemmerle et al. 2009; see data/README.md)."
# shellcheck disable=SC2086  # the options are words
"$bin" odometry "$log" --out "$out/odometry" --quiet $timing
# shellcheck disable=SC2086
"$bin" slam "$log" --out "$out" $timing
echo
echo "All 1172 relations (local and long), mean +- std of the translation [cm] and rotation [deg] errors:"
printf "%-14s %8s %10s %10s %10s %10s %10s\n" trajectory count mean_t_cm std_t_cm max_t_cm mean_r_deg std_r_deg
for t in "log-odometry:$out/odometry/log_odometry.tsv" "psm-odometry:$out/odometry/trajectory.tsv" "slam:$out/trajectory.tsv"; do
  "$bin" eval --trajectory "${t#*:}" --relations "$relations" | awk -v name="${t%%:*}" '$1 == "relations" { $1 = name; printf "%-14s %8s %10s %10s %10s %10s %10s\n", $1, $2, $3, $4, $5, $6, $7 }'
done
echo "(graph mapping, Kuemmerle et al. 2009: 0.4 +- 0.9 cm; Cartographer, Hess et al. 2016: 3.19 +- 3.63 cm)"
echo
echo "Local (1044, <= 2 s apart) and long (128) relations, and how tightly SLAM's poses and the relations' own lay the scans:"
# shellcheck disable=SC2086
"$bin" eval --trajectory "$out/trajectory.tsv" --relations "$relations" --consistency "$log" $timing | sed -n '/^metric/,$p' 
