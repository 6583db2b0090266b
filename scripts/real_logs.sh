#!/usr/bin/env bash
# The real-log harness: every log in the shared datasets folder (CARMEN
# *.log.gz and the DP-SLAM loop) imported with the standard odometry noise
# under seeds 1..5, run through the wall SLAM (slam_rawlog.yaml) and MRPT's
# ICP-SLAM (icp_rawlog.yaml), each evaluated with its own dead reckoning
# against the log's reference poses (wallslam eval --align se2).
#
#   scripts/real_logs.sh [OUT_DIR]            (default out/real_logs)
#   SEEDS="1 2" BUILD=build scripts/real_logs.sh out/quick
#   SLAM_ARGS="--set slam.plugin=ekf" scripts/real_logs.sh out/ekf   (extra arguments of the wall-SLAM runs)
#
# Writes OUT_DIR/summary.csv (a row per log and seed), OUT_DIR/table.md
# (medians per log, the README's table) and OUT_DIR/maps/<log>.png (the wall
# map of seed 1). Logs without reference poses (DP-SLAM's loop5) get a map
# and no ATE. Skips with a message when the datasets folder is absent.
set -uo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out/real_logs}"
BUILD="${BUILD:-build}"
SEEDS="${SEEDS:-1 2 3 4 5}"
read -r -a SLAM_EXTRA <<< "${SLAM_ARGS:-}"
DATASETS="${DATASETS:-../shared/datasets}"
CLI="$BUILD/bin/wallslam"

if [ ! -d "$DATASETS" ]; then
  echo "real_logs: no datasets folder at $DATASETS; nothing to measure (skipped)"
  exit 0
fi
if [ ! -x "$CLI" ]; then
  echo "real_logs: $CLI not built (run make first)" >&2
  exit 1
fi

mkdir -p "$OUT/maps"
SUMMARY="$OUT/summary.csv"
echo "log,seed,scans,ate_dead_reckoning_m,ate_wall_slam_m,ate_icp_slam_m,time_wall_slam_s,time_icp_slam_s,wall_slam_exit,icp_slam_exit,wall_slam_heading_jumps,wall_slam_heading_step_max_deg" > "$SUMMARY"

# The ATE RMSE of a trajectory against the reference, or "" when none.
ate() {
  [ -s "$1" ] && [ -s "$2" ] || return 0
  "$CLI" eval --est "$1" --gt "$2" --align se2 2>/dev/null | sed -n 's/.*"ate_rmse_m": \([-0-9.e+]*\).*/\1/p'
}

# The wall SLAM's trajectory against the reference, from one evaluation:
# "<ATE>,<scan-to-scan turns over 5 degrees off the reference's>,<the
# largest such difference, degrees>", each empty without a reference.
slam_errors() {
  [ -s "$1" ] && [ -s "$2" ] || { echo ",,"; return 0; }
  "$CLI" eval --est "$1" --gt "$2" --align se2 2>/dev/null |
    awk -F': ' '/"ate_rmse_m"/ {a=$2} /"heading_steps_over_5deg"/ {n=$2} /"heading_step_error_max_deg"/ {m=$2}
                END {gsub(/[ ,]/, "", a); gsub(/[ ,]/, "", n); gsub(/[ ,]/, "", m); print a "," n "," m}'
}

# Runs a pipeline; prints "<seconds> <exit code>".
timed_run() {
  local t0 t1 rc
  t0=$(date +%s.%N)
  "$CLI" run "$@" -q > /dev/null 2>> "$OUT/runs.log"
  rc=$?
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" -v rc="$rc" 'BEGIN { printf "%.2f %d\n", b - a, rc }'
}

logs=$(ls "$DATASETS"/carmen/*.log.gz "$DATASETS"/dpslam/*.log.gz 2>/dev/null)
for log in $logs; do
  name=$(basename "$log" .log.gz)
  for seed in $SEEDS; do
    dir="$OUT/$name/seed$seed"
    mkdir -p "$dir"
    if ! "$CLI" import-carmen "$log" -o "$dir/in.rawlog" --gt "$dir/reference.tum" \
        --odometry-noise standard --seed "$seed" 2> "$dir/import.txt"; then
      echo "real_logs: import of $log failed: $(tail -n 1 "$dir/import.txt")" >&2
      continue
    fi
    scans=$(sed -n 's/.*"scans": \([0-9]*\),.*/\1/p' "$dir/in.import.json" | head -n 1)
    read -r t_slam rc_slam < <(timed_run share/pipelines/slam_rawlog.yaml --var "RAWLOG=$dir/in.rawlog" --out "$dir/slam" "${SLAM_EXTRA[@]}")
    read -r t_icp rc_icp < <(timed_run share/pipelines/icp_rawlog.yaml --var "RAWLOG=$dir/in.rawlog" --out "$dir/icp")
    ate_dr=$(ate "$dir/slam/odometry.tum" "$dir/reference.tum")
    IFS=, read -r ate_slam jumps jump_max < <(slam_errors "$dir/slam/slam.tum" "$dir/reference.tum")
    ate_icp=$(ate "$dir/icp/icp_slam.tum" "$dir/reference.tum")
    echo "$name,$seed,$scans,$ate_dr,$ate_slam,$ate_icp,$t_slam,$t_icp,$rc_slam,$rc_icp,$jumps,$jump_max" >> "$SUMMARY"
    echo "real_logs: $name seed $seed: scans $scans, ATE dead reckoning ${ate_dr:--} m, wall SLAM ${ate_slam:--} m, ICP-SLAM ${ate_icp:--} m"
  done
  first=$(echo $SEEDS | cut -d' ' -f1)
  [ -f "$OUT/$name/seed$first/slam/map.png" ] && cp "$OUT/$name/seed$first/slam/map.png" "$OUT/maps/$name.png"
done

# Medians per log over the seeds.
median() { sort -g | awk '{v[NR]=$1} END {if (NR==0) print "-"; else if (NR%2) print v[(NR+1)/2]; else print (v[NR/2]+v[NR/2+1])/2}'; }
# "k of n": the runs of a log whose wall SLAM exited non-zero (it failed and said why in runs.log).
failed_runs() { awk -F, -v n="$1" 'NR>1 && $1==n {t++; if ($9!=0) f++} END {printf "%d of %d", f, t}' "$SUMMARY"; }
# "k of n": the runs of a log whose wall SLAM turned by over 5 degrees more or
# less than the reference between two scans.
jump_runs() { awk -F, -v n="$1" 'NR>1 && $1==n && $11!="" {t++; if ($11>0) f++} END {if (t) printf "%d of %d", f, t; else printf "-"}' "$SUMMARY"; }
column_of() { awk -F, -v n="$1" -v c="$2" 'NR>1 && $1==n && $c!="" {print $c}' "$SUMMARY"; }
{
  echo "| log | scans | dead reckoning ATE | wall SLAM ATE | ICP-SLAM ATE | wall SLAM time | ICP-SLAM time | wall SLAM runs failed | wall SLAM runs with a heading jump over 5° |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  for name in $(awk -F, 'NR>1 {print $1}' "$SUMMARY" | uniq); do
    fmt() { local v; v=$(median); [ "$v" = "-" ] && echo "-" || printf "$1" "$v"; }
    echo "| $name | $(column_of "$name" 3 | head -n 1) | $(column_of "$name" 4 | fmt '%.2f m') | $(column_of "$name" 5 | fmt '%.2f m') | $(column_of "$name" 6 | fmt '%.2f m') | $(column_of "$name" 7 | fmt '%.1f s') | $(column_of "$name" 8 | fmt '%.1f s') | $(failed_runs "$name") | $(jump_runs "$name") |"
  done
} > "$OUT/table.md"
cat "$OUT/table.md"
echo "real_logs: $SUMMARY, $OUT/table.md, maps in $OUT/maps/"
