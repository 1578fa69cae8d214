#!/usr/bin/env bash
# Regenerates the clay.v1 client from proto/ and rebundles the viewer into
# crates/clay-server/src/web/assets/ (committed; clayd embeds it).
set -euo pipefail
cd "$(dirname "$0")"
[ -d node_modules ] || npm ci
npm run build
