#!/usr/bin/env bash
# The README's main job: matches the MIT CSAIL scan pairs bundled in data/ with PSM, PSM after scan
# restoration (linear interpolation) and PCL's ICP, and prints every result beside the ground-truth
# relation (Kümmerle et al. 2009) and its error, then each method's summary from `polarscan eval`.
#
# usage: scripts/main-job.sh [PAIRS_DIR]    (default data/mit-csail/pairs; build first: scripts/build.sh)
# The binary is build/apps/polarscan, or $POLARSCAN if set. Every match starts from a zero guess.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${POLARSCAN:-build/apps/polarscan}"
pairs="${1:-data/mit-csail/pairs}"
if [ ! -x "$bin" ]; then
  echo "main-job: $bin not found; build it first with scripts/build.sh" >&2
  exit 2
fi
if [ ! -f "$pairs/truth.tsv" ]; then
  echo "main-job: $pairs/truth.tsv not found (expected the simulator's pair format)" >&2
  exit 2
fi

# method label and the `polarscan match` options that run it
labels=("psm" "psm+linear" "icp")
options=("--method psm" "--method psm --restore linear" "--method icp")

# The value of a numeric or boolean key of the one-line JSON object `polarscan match --json` prints.
json_value() { sed -n "s/.*\"$2\":\([^,}]*\).*/\1/p" <<<"$1"; }

echo "Pose of each cur scan's sensor in its ref scan's frame (x, y in m, theta in deg), from a zero guess;"
echo "truth: the MIT CSAIL ground-truth relation; err_t = |t - t_true|, err_th = |theta - theta_true|."
echo "Data: Cyrill Stachniss (MIT CSAIL), relations by Kuemmerle et al. 2009 (see data/README.md)."
echo
printf "%-16s %-11s %8s %8s %8s  %8s %8s %8s  %8s %10s %5s %9s\n" \
  pair method x y theta true_x true_y true_th err_t_cm err_th_deg conv match_us
while IFS=$'\t' read -r id _family dx dy dtheta _movers; do
  [ "$id" = "id" ] && continue
  for k in "${!labels[@]}"; do
    # exit status 1 (not converged) is a result, not a failure of the job
    json="$("$bin" match "$pairs/${id}_ref.pcd" "$pairs/${id}_cur.pcd" ${options[$k]} --json 2>/dev/null)" || [ $? -eq 1 ]
    awk -v id="$id" -v method="${labels[$k]}" -v dx="$dx" -v dy="$dy" -v dth="$dtheta" \
        -v x="$(json_value "$json" x)" -v y="$(json_value "$json" y)" -v th="$(json_value "$json" theta)" \
        -v conv="$(json_value "$json" converged)" -v us="$(json_value "$json" match_us)" 'BEGIN {
      pi = atan2(0, -1); deg = 180 / pi
      dr = th - dth; while (dr > pi) dr -= 2 * pi; while (dr <= -pi) dr += 2 * pi
      printf "%-16s %-11s %8.4f %8.4f %8.3f  %8.4f %8.4f %8.3f  %8.2f %10.3f %5s %9.1f\n", id, method, x, y, th * deg,
             dx, dy, dth * deg, 100 * sqrt((x - dx) ^ 2 + (y - dy) ^ 2), (dr < 0 ? -dr : dr) * deg,
             (conv == "true" ? "yes" : "no"), us }'
  done
done <"$pairs/truth.tsv"

echo
methods="$(IFS=,; echo "${labels[*]}")"
if "$bin" eval --help >/dev/null 2>&1; then
  "$bin" eval --pairs "$pairs" --methods "$methods"
fi
