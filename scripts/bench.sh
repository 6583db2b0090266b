#!/usr/bin/env bash
# The performance report: every benchmark in tests/bench/ (Google
# Benchmark, JSON out) and the whole pipelines timed on the mock town drive
# (in process from the simulator, and from its rawlog) and, when the shared
# datasets are there, on a real log, and the drive through the 1 km city;
# then bench/results.json and
# docs/performance.md with its plots, stamped with CPU and compiler.
#   scripts/bench.sh [BUILD]        (default build; `make bench` builds Release first)
# Timings need a quiet machine: nothing else should run meanwhile.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
OUT="${OUT:-bench}"
DATASETS="${DATASETS:-../shared/datasets}"
PYTHON="${PYTHON:-/usr/bin/python3}"
CLI="$BUILD/bin/wallslam"
[ -x "$CLI" ] || { echo "bench: $CLI not built (run make first)" >&2; exit 2; }

rm -rf "$OUT/raw" "$OUT/runs"
mkdir -p "$OUT/raw" "$OUT/runs"

for b in "$BUILD"/bin/bench_*; do
  name=$(basename "$b")
  echo "bench: $name" >&2
  "$b" --benchmark_format=json --benchmark_out="$OUT/raw/$name.json" --benchmark_out_format=json \
    --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > /dev/null
done

# Whole pipelines, each with its timing in metrics.json, and the process's
# elapsed and CPU time and peak memory (GNU time).
run_timed() {
  local name="$1"; shift
  echo "bench: pipeline $name" >&2
  /usr/bin/time -f '%e %U %S %M' -o "$OUT/runs/$name.time" "$CLI" "$@" --out "$OUT/runs/$name" -q
}
run_timed slam_sim run share/pipelines/slam_sim.yaml
"$CLI" simulate share/worlds/mock_town.yaml --route share/worlds/mock_town_route.yaml --seed 1 \
  -o "$OUT/runs/mock_town.rawlog" -q
run_timed slam_rawlog_mock_town run share/pipelines/slam_rawlog.yaml --var "RAWLOG=$OUT/runs/mock_town.rawlog"
run_timed icp_rawlog_mock_town run share/pipelines/icp_rawlog.yaml --var "RAWLOG=$OUT/runs/mock_town.rawlog"
# MRPT's own icp-slam application on the same rawlog (its classic demo
# settings, without windows or 3-D scenes), timed the same way. It is cut
# after APP_SECONDS (the mock town takes it most of an hour): its CPU time
# is then a lower bound, and the report says so.
ICP_INI=/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini
APP_SECONDS="${APP_SECONDS:-300}"
run_icp_app() {
  local name="$1" rawlog="$2"
  if ! command -v icp-slam > /dev/null || [ ! -f "$ICP_INI" ]; then
    echo "bench: no icp-slam application (mrpt-apps); $name left out" >&2
    return 0
  fi
  echo "bench: MRPT icp-slam app $name" >&2
  mkdir -p "$OUT/runs/$name"
  sed -e "s|^rawlog_file=.*|rawlog_file=$(realpath "$rawlog")|; s|^SHOW_PROGRESS_3D_REAL_TIME=1|SHOW_PROGRESS_3D_REAL_TIME=0|" \
      -e 's|^SAVE_3D_SCENE=1|SAVE_3D_SCENE=0|; s|^SAVE_POSE_LOG=0|SAVE_POSE_LOG=1|' "$ICP_INI" > "$OUT/runs/$name/run.ini"
  local status=0
  (cd "$OUT/runs/$name" && /usr/bin/time -f '%e %U %S %M' -o "../$name.app.time" \
     timeout "$APP_SECONDS" icp-slam run.ini > app.log 2>&1) || status=$?
  if [ "$status" = 124 ]; then echo cut > "$OUT/runs/$name.app.cut"
  elif [ "$status" != 0 ]; then echo "bench: icp-slam failed on $name (exit $status); see $OUT/runs/$name/app.log" >&2; fi
}

run_icp_app icp_slam_app_mock_town "$OUT/runs/mock_town.rawlog"
real=$(ls "$DATASETS"/carmen/*.log.gz 2>/dev/null | head -n 1 || true)
if [ -n "$real" ]; then
  name=$(basename "$real" .log.gz)
  "$CLI" import-carmen "$real" -o "$OUT/runs/$name.rawlog" --odometry-noise standard --seed 1 2> /dev/null
  run_timed "slam_rawlog_$name" run share/pipelines/slam_rawlog.yaml --var "RAWLOG=$OUT/runs/$name.rawlog"
  run_timed "icp_rawlog_$name" run share/pipelines/icp_rawlog.yaml --var "RAWLOG=$OUT/runs/$name.rawlog"
  run_icp_app "icp_slam_app_$name" "$OUT/runs/$name.rawlog"
fi

# The 1 km city: the whole 25 km drive through wall SLAM with its 3-D
# outputs, and its ATE (CITY=0 leaves it out; it takes several minutes).
# Bad walls are taken out where they are, without going back: the repair's
# copies of a state of 2,000 walls would cost more memory than the run.
if [ "${CITY:-1}" != 0 ]; then
  run_timed city_1km run share/pipelines/slam_sim.yaml --var WORLD=../worlds/city_1km.yaml \
    --var ROUTE=../worlds/city_1km_route.yaml --set slam.params.repair=off
  "$CLI" eval --est "$OUT/runs/city_1km/slam.tum" --gt "$OUT/runs/city_1km/ground_truth.tum" --align se2 \
    > "$OUT/runs/city_1km/ate.json"
fi

"$PYTHON" scripts/bench_report.py --bench "$OUT" --build "$BUILD" --docs docs
