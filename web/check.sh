#!/usr/bin/env bash
# CI: rebuilds the viewer from a clean install and fails if the committed
# generated client or bundle differs from what the sources give.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
git diff --exit-code -- src/gen ../crates/clay-server/src/web/assets
untracked=$(git ls-files --others --exclude-standard -- src/gen ../crates/clay-server/src/web/assets)
if [ -n "$untracked" ]; then
  echo "web/check.sh: untracked generated files: $untracked" >&2
  exit 1
fi
echo "web bundle is up to date"
