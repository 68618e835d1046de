#!/usr/bin/env bash
# Installs, builds, and runs the whole test suite: the GoogleTest and pytest suites through ctest on the
# Release build, then the sanitizer stage (scripts/sanitize.sh: the unit tests under ASan + UBSan, the fuzz
# smoke over the seed corpora, the two-thread test under TSan). POLARSCAN_SKIP_SANITIZERS=1 stops after
# ctest (a quick local run; CI never sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [ "${POLARSCAN_SKIP_SANITIZERS:-0}" = 1 ]; then
  echo "test.sh: POLARSCAN_SKIP_SANITIZERS=1: the sanitizer stage (scripts/sanitize.sh) was not run"
  exit 0
fi
bash scripts/sanitize.sh
