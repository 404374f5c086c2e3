#!/usr/bin/env bash
# The main job: builds fleetmap and runs the default demo on a real floor plan.
# Today (issue 2) this is the perception demo: a simulated Pioneer with a 180-degree 8 m SICK laser
# on the KTH campus floor 50041193 (config/worlds/kth_demo.yaml), and the replay of the real Intel Research Lab laser log through
# line fitting and scan matching, then one robot exploring a small KTH floor (map.svg).
# Outputs go to out/demo/ (SVG figures and JSON metrics).
# Usage: scripts/demo.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
scripts/install-deps.sh
cmake --preset release
cmake --build --preset release --target fleetmap
bin=build/release/tools/fleetmap/fleetmap
"$bin" render --world config/worlds/kth_demo.yaml --out "$out/render"
"$bin" scan --log tests/data/laser/intel-corrected.log.gz --out "$out/scan"
# One robot exploring a small real KTH floor to the end (paper EXPLORATION, in one process).
# Odometry is perfect here: under the sensor file's odometry noise the robot still loses its
# position (open work, issue 3), so the noisy run is not part of the demo.
"$bin" explore --world config/worlds/kth/50055647.world --strategy paper-predicted \
  --no-odometry-noise --out "$out/explore"
echo "demo: figures and metrics written under $out/ (open $out/render/scan.svg and $out/explore/map.svg)"
