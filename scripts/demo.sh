#!/usr/bin/env bash
# The headless demo: what Seamster does, end to end, without a display. Writes into out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-release}
cli="$build/src/cli/seamster-cli"
out=out/demo
mkdir -p "$out"
echo "== validate the example patterns"
"$cli" validate patterns/*.json
echo
echo "== the two-panel skirt"
"$cli" info patterns/skirt_two_panel.json
has() { "$cli" --help | grep -q "^  $1 "; }
if has mesh; then
  echo; echo "== mesh it at 10 mm"
  "$cli" mesh patterns/skirt_two_panel.json --edge-length 10 --out "$out/skirt_mesh.obj" --report "$out/skirt_mesh.json"
fi
if has sew; then
  echo; echo "== sew it"
  "$cli" sew patterns/skirt_two_panel.json --out "$out/skirt.glb" --report "$out/skirt_sew.json" --series "$out/skirt_series.csv"
fi
echo; echo "Results in $out/"
