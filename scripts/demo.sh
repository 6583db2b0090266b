#!/usr/bin/env bash
# Runs the default pipeline and says where its outputs are.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
OUT="${OUT:-out/demo}"
RAWLOG="/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"

rm -rf "$OUT"
"$BUILD/bin/wallslam" run share/pipelines/odometry_rawlog.yaml --var "RAWLOG=$RAWLOG" --out "$OUT" --bench
echo
echo "demo outputs in $OUT/:"
ls -1 "$OUT" | sed 's/^/  /'
