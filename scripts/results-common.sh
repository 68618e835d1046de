# Sourced by scripts/results.sh and scripts/slam-results.sh (from the repository root): the CLI, the shared
# data, the output folders, a scratch folder removed on exit, and run(), which echoes a command before it.
bin="${POLARSCAN:-build/apps/polarscan}"
shared="${POLARSCAN_SHARED_DATA:-../shared/data}"
out=docs/results
figs=docs/figures
mkdir -p "$out" "$figs"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
run() { echo "+ $*" >&2; "$@"; }
