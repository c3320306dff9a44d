#!/bin/sh
# CTest entry of the player-page test (player_test.mjs): exit 77 (skipped) with a message where
# Node is missing; the script itself skips where Chromium is.
#   run.sh COHABIT_BINARY SOURCE_DIR [--screenshot FILE.png]
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: Node.js is not installed (Debian package nodejs; scripts/deps installs it)"
  exit 77
fi
exec node "$(dirname "$0")/player_test.mjs" "$@"
