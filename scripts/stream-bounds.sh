#!/usr/bin/env bash
# Memory bound of the streaming readers (docs/reliability.md): writes a synthetic CARMEN log of SCANS
# FLASER scans (default 10^6, BEAMS beams each, default 181, gzip) with ODOM lines and one relation per
# RELATION_EVERY scans (default 1000), then runs `polarscan convert` (every scan to a binary PCD) and
# `polarscan eval --log --relations --methods psm` on it and prints the peak RSS of each (GNU time).
# Everything goes to WORK (default a fresh directory under /tmp), removed at the end unless KEEP=1.
# STEPS="convert eval" (default) runs both; STEPS=eval skips writing SCANS files.
#   scripts/stream-bounds.sh [SCANS] [BUILD]
set -euo pipefail
cd "$(dirname "$0")/.."
scans="${1:-1000000}"
build="${2:-build}"
beams="${BEAMS:-181}"
every="${RELATION_EVERY:-1000}"
work="${WORK:-$(mktemp -d /tmp/polarscan-stream-XXXXXX)}"
cli="$build/apps/polarscan"
[ -x "$cli" ] || { echo "stream-bounds.sh: build $cli first" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "stream-bounds.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }
[ "${KEEP:-0}" = 1 ] || trap 'rm -rf "$work"' EXIT

# A robot driving 1 cm per scan along a 10 m wide corridor at 10 Hz; ranges to the side walls.
awk -v n="$scans" -v beams="$beams" -v every="$every" -v rel="$work/log.relations" 'BEGIN {
  pi = atan2(0, -1); srand(1);
  for (k = 0; k < n; ++k) {
    t = 1000 + 0.1 * k; x = 0.01 * k;
    line = "FLASER " beams;
    for (i = 0; i < beams; ++i) {
      b = -pi / 2 + i * pi / (beams - 1); s = sin(b); c = cos(b);
      r = (s > 0.1 || s < -0.1) ? 5 / (s < 0 ? -s : s) : 80;
      if (r > 30) r = 81.91;
      line = line sprintf(" %.3f", r + 0.005 * (rand() - 0.5));
    }
    printf "%s %.3f 0 0 %.3f 0 0 %.3f host %.3f\n", line, x, x, t, t;
    printf "ODOM %.3f 0 0 0.1 0 0 %.3f host %.3f\n", x + 0.005, t + 0.05, t + 0.05;
    if (k > 0 && k % every == 0) printf "%.3f %.3f 0.01 0 0 0 0 0\n", t - 0.1, t > rel;
  }
}' | gzip -1 > "$work/log.clf.gz"
echo "log: $scans scans of $beams beams, $(wc -l < "$work/log.relations") relations, $(du -h "$work/log.clf.gz" | cut -f1) gzip"

measure() {  # measure LABEL COMMAND...: runs it, prints wall time and peak RSS
  local label="$1"
  shift
  /usr/bin/time -f "%e %M" -o "$work/time.txt" "$@" > "$work/$label.out" 2> "$work/$label.err" || {
    echo "$label failed:"; tail -n 5 "$work/$label.err"; exit 1; }
  read -r seconds rss_kb < "$work/time.txt"
  printf '%-8s %8.1f s  peak RSS %6.1f MB\n' "$label" "$seconds" "$(awk -v k="$rss_kb" 'BEGIN { print k / 1024 }')"
}
steps="${STEPS:-convert eval}"
if [[ " $steps " == *" convert "* ]]; then
  measure convert "$cli" convert "$work/log.clf.gz" --binary --out "$work/scans"
  echo "         $(find "$work/scans" -name '*.pcd' | wc -l) scan files"
  rm -rf "$work/scans"
fi
if [[ " $steps " == *" eval "* ]]; then
  measure eval "$cli" eval --log "$work/log.clf.gz" --relations "$work/log.relations" --methods psm
  grep -m1 "^# relations" "$work/eval.out" || true
fi
