#!/usr/bin/env bash
# The README's main job: the MIT CSAIL scans bundled in data/ (60 FLASER scans and the 31 ground-truth
# relations among them, Kuemmerle et al. 2009) are matched with PSM, the robust pipeline (psm+moved), PSM
# after the paper's scan restoration (linear interpolation) and PCL's ICP, each from the odometry guess;
# every match is printed beside the ground-truth relation, then each method's summary (Kuemmerle's
# relation metric). Then SLAM on the whole bundled MIT CSAIL log (scripts/slam-main-job.sh): the map and the
# errors of the log's odometry, PSM odometry and SLAM on all 1172 relations.
#
# usage: scripts/main-job.sh [METHODS]   (default psm,psm+moved,psm+linear,icp; build first: scripts/build.sh)
# The binary is build/apps/polarscan, or $POLARSCAN if set.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${POLARSCAN:-build/apps/polarscan}"
methods="${1:-psm,psm+moved,psm+linear,icp}"
log=data/mit-csail/mit-csail_extract.clf
relations=data/mit-csail/mit-csail_extract.relations
if [ ! -x "$bin" ]; then
  echo "main-job: $bin not found; build it first with scripts/build.sh" >&2
  exit 2
fi
per_pair="$(mktemp)"
summary="$(mktemp)"
trap 'rm -f "$per_pair" "$summary"' EXIT
"$bin" eval --log "$log" --relations "$relations" --methods "$methods" --per-pair "$per_pair" >"$summary"

echo "MIT CSAIL (data by Cyrill Stachniss; relations by Kuemmerle et al. 2009; see data/README.md)."
echo "Each relation: the later scan matched against the earlier one from the odometry guess."
echo "Columns per method: translation error [cm] / rotation error [deg] against the ground-truth relation,"
echo "'*' marks a match that did not converge (its error is then that of the odometry guess it falls back to)."
echo
awk -F'\t' -v methods="odometry,$methods" '
  BEGIN { n = split(methods, m, ","); pi = atan2(0, -1) }
  NR == 1 { next }
  { key = $1 SUBSEP $2; et[key] = $9; er[key] = $10; ok[key] = $6
    if (!($1 in seen)) { seen[$1] = 1; order[++rows] = $1 } }
  END {
    printf "%-4s %-37s", "#", "relation t1-t2 [s]"
    for (k = 1; k <= n; ++k) printf " %17s", m[k]
    printf "\n"
    for (r = 1; r <= rows; ++r) {
      id = order[r]; printf "%-4d %-37s", r, id
      for (k = 1; k <= n; ++k) {
        key = id SUBSEP m[k]; failed = (ok[key] != 1)
        t = failed ? et[id SUBSEP "odometry"] : et[key]; a = failed ? er[id SUBSEP "odometry"] : er[key]
        printf " %7.2f / %6.3f%s", 100 * t, a * 180 / pi, failed ? "*" : " "
      }
      printf "\n"
    }
  }' "$per_pair"
echo
cat "$summary"
echo
bash scripts/slam-main-job.sh
