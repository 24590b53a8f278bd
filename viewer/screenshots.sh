#!/usr/bin/env bash
# Regenerates the viewer screenshots of docs/images/ (README "The viewer", docs/viewer.md) under a
# private Xvfb: ./viewer/screenshots.sh [BUILD_DIR] (default build).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [ "${1:-}" != "--inside-xvfb" ]; then
  viewer=$(cd "${1:-$root/build}" && pwd)/bin/fdphong-viewer
  [ -x "$viewer" ] || { echo "screenshots.sh: $viewer is not built" >&2; exit 1; }
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "${BASH_SOURCE[0]}" --inside-xvfb "$viewer"
fi
v=$2
o=$root/docs/images
"$v" --frames 6 --size 480x300 --no-panel --no-stats --mode phong --screenshot "$o/viewer-phong.png"
"$v" --frames 6 --size 480x300 --no-panel --no-stats --mode gouraud --screenshot "$o/viewer-gouraud.png"
"$v" --frames 6 --size 480x300 --no-panel --no-stats --mode subdiv --level 8 --screenshot "$o/viewer-subdiv.png"
"$v" --frames 6 --size 480x300 --no-panel --no-stats --mode mixed --screenshot "$o/viewer-mixed.png"
"$v" --frames 6 --size 480x300 --no-panel --no-stats --mode quadratic --screenshot "$o/viewer-quadratic.png"
"$v" --frames 6 --size 720x450 --no-panel --no-stats --screenshot-ui --mode gouraud --view heatmap \
     --screenshot "$o/viewer-heatmap-gouraud.png"
"$v" --frames 6 --size 720x450 --no-panel --no-stats --screenshot-ui --mode subdiv --level 4 --view heatmap \
     --screenshot "$o/viewer-heatmap-subdiv.png"
"$v" --frames 6 --size 960x600 --screenshot-ui --mode subdiv --level 4 --view split --wireframe --camera 20,25,0 \
     --screenshot "$o/viewer-panel.png"
