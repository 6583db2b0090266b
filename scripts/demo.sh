#!/usr/bin/env bash
# Runs the default pipeline — the lab site explored in closed loop: the
# simulator, dead reckoning, walls, the compressed EKF and the paper's
# state-machine explorer — and says where its outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
OUT="${OUT:-out/demo}"

rm -rf "$OUT"
"$BUILD/bin/wallslam" run share/pipelines/explore_lab.yaml --out "$OUT" --bench
"$BUILD/bin/wallslam" report "$OUT"
echo
echo "exploration ($OUT/explore_metrics.json):"
cat "$OUT/explore_metrics.json"
echo
echo "demo outputs in $OUT/ (report.html: everything on one page, open it in a browser; explore.png: map, path,"
echo "decision points, region; map.png: the wall map):"
ls -1 "$OUT" | sed 's/^/  /'
