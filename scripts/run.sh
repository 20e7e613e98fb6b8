#!/usr/bin/env bash
# README's first command: sets up, builds and runs Seamster's main job. With a display and the desktop
# app built, it opens the app on the default example; otherwise it runs the headless demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
if [ -n "${DISPLAY:-}" ] && [ -x build-release/src/app/seamster ]; then
  exec build-release/src/app/seamster patterns/skirt_two_panel.json
fi
exec bash scripts/demo.sh build-release
