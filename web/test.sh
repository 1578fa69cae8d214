#!/usr/bin/env bash
# The viewer's browser test: builds clayd and clay (release) if needed,
# installs Debian's chromium and the npm packages if missing, runs web/tests/
# against the real binaries, and ends with `N passed, M failed`.
set -euo pipefail
cd "$(dirname "$0")"
root=$(cd .. && pwd)
target=${CARGO_TARGET_DIR:-$root/target}
export CLAYD=${CLAYD:-$target/release/clayd}
export CLAY=${CLAY:-$(dirname "$CLAYD")/clay}
if [ "${CLAYD_SKIP_BUILD:-}" != 1 ]; then
  (cd "$root" && cargo build --release -p clay-server -p clay-cli --bin clayd --bin clay)
fi
export CHROMIUM=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$CHROMIUM" ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
fi
[ -d node_modules/playwright-core ] || npm ci --no-audit --no-fund
log=$(mktemp)
status=0
node --test --test-reporter=tap --test-timeout=180000 tests/ | tee "$log" || status=$?
passed=$(sed -n 's/^# pass \([0-9]*\)$/\1/p' "$log" | tail -1)
failed=$(sed -n 's/^# fail \([0-9]*\)$/\1/p' "$log" | tail -1)
rm -f "$log"
passed=${passed:-0}
failed=${failed:-0}
if [ "$status" -ne 0 ] && [ "$failed" -eq 0 ]; then failed=1; fi
echo "$passed passed, $failed failed"
[ "$status" -eq 0 ] && [ "$failed" -eq 0 ]
