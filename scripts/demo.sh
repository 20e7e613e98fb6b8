#!/usr/bin/env bash
# The headless demo: what Seamster does, end to end, without a display. Writes into out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-release}
cli="$build/src/cli/seamster-cli"
out=out/demo
mkdir -p "$out"
echo "== validate the example patterns"
"$cli" validate patterns/*.json patterns/*/*.json
echo; echo "== the two-panel skirt"
"$cli" info patterns/skirt_two_panel.json
echo; echo "== mesh it at 10 mm"
"$cli" mesh patterns/skirt_two_panel.json --edge-length 10 --out "$out/skirt_mesh.glb" --report "$out/skirt_mesh.json"
echo; echo "== sew a skirt onto the default size-38 mannequin (25 mm particles for a quick demo)"
"$cli" sew patterns/scenes/skirt_two_panel_on_body.json --edge-length 25 --out "$out/skirt.glb" \
  --report "$out/skirt_sew.json" --series "$out/skirt_series.csv"
echo; echo "== render previews"
for view in front side; do
  "$cli" render "$out/skirt.glb" --body bodies/mannequin_size38.obj --view "$view" --out "$out/skirt_$view.png"
done
echo; echo "Results in $out/"
