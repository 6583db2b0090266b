#!/usr/bin/env bash
# The fault table: the wall SLAM on the simulated mock town route
# (slam_sim.yaml) under seeds 1..10, clean and with each sensor fault alone,
# each run's ATE (wallslam eval --align se2, as the README's figures) against
# the clean run of the same seed, and the faults each run
# counted in metrics.json.
#   scripts/faults.sh [OUT]     (default out/faults)
#   SEEDS="1 2" JOBS=2 BUILD=build scripts/faults.sh out/quick
# Writes OUT/faults.csv (fault, seed, ATE, clean ATE, ratio, faults counted)
# and OUT/table.md (per fault: worst ratio, median ATE, runs within 2x clean).
set -uo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out/faults}"
BUILD="${BUILD:-build}"
SEEDS="${SEEDS:-1 2 3 4 5 6 7 8 9 10}"
JOBS="${JOBS:-2}"
CLI="$(pwd)/$BUILD/bin/wallslam"
if [ ! -x "$CLI" ]; then
  echo "faults: $CLI not built (run make first)" >&2
  exit 2
fi

# name|simulator settings
FAULTS=(
  "clean|"
  "nan_5pct|sim.laser_nan=0.05"
  "dropout_20pct|sim.laser_dropout=0.2"
  "dropout_50pct|sim.laser_dropout=0.5"
  "imu_outage_100s|sim.imu_outages=[100,200]"
  "jitter_0.1s|sim.stamp_jitter=0.1"
  "backward_1pct|sim.stamp_backwards=0.01"
  "encoder_glitch_1pct|sim.encoder_glitch=0.01"
)

one_run() {
  local name="${1%%|*}" set="${1#*|}" seed="$2" dir="$OUT/runs/${1%%|*}/seed$2"
  local args=(run share/pipelines/slam_sim.yaml --var SEED="$seed" --out "$dir" -q --no-timing)
  [ -n "$set" ] && args+=(--set "$set")
  "$CLI" "${args[@]}" > /dev/null 2> "$dir.stderr"
  local rc=$?
  local ate=nan
  if [ -s "$dir/slam.tum" ]; then
    ate=$("$CLI" eval --est "$dir/slam.tum" --gt "$dir/ground_truth.tum" --align se2 2>/dev/null |
      grep -o '"ate_rmse_m": *[0-9.e+-]*' | head -1 | grep -o '[0-9.e+-]*$')
  fi
  local counted
  counted=$(grep -o '"faults_total": *[0-9]*' "$dir/metrics.json" 2>/dev/null | grep -o '[0-9]*$')
  echo "$name,$seed,${ate:-nan},$rc,${counted:-0}"
}
export -f one_run
export OUT CLI

mkdir -p "$OUT"
for f in "${FAULTS[@]}"; do mkdir -p "$OUT/runs/${f%%|*}"; done
for f in "${FAULTS[@]}"; do for s in $SEEDS; do printf '%s\t%s\n' "$f" "$s"; done; done |
  xargs -P "$JOBS" -L 1 -d '\n' bash -c 'IFS=$'"'"'\t'"'"' read -r f s <<< "$0"; one_run "$f" "$s"' > "$OUT/raw.csv"

# Each run against the clean run of its seed.
awk -F, '
  { ate[$1","$2] = $3; rc[$1","$2] = $4; n[$1","$2] = $5; names[$1] = 1; seeds[$2] = 1 }
  END {
    print "fault,seed,ate_m,clean_ate_m,ratio,exit,faults_counted"
    for (f in names) for (s in seeds) {
      k = f "," s; c = ate["clean," s]
      r = (c > 0 && ate[k] != "nan") ? ate[k] / c : "nan"
      printf "%s,%s,%s,%s,%s,%s,%s\n", f, s, ate[k], c, r, rc[k], n[k]
    }
  }' "$OUT/raw.csv" | sort -t, -k1,1 -k2,2n > "$OUT/faults.csv"

{
  echo "| fault | median ATE (m) | worst ATE / clean | runs within 2x clean | faults counted (median) |"
  echo "| --- | --- | --- | --- | --- |"
  for f in "${FAULTS[@]}"; do
    name="${f%%|*}"
    grep "^$name," "$OUT/faults.csv" | awk -F, -v name="$name" '
      function median(v, n,    i, j, t) {  # insertion sort; mawk has no asort
        for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
        return (n % 2) ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
      }
      { n++; a[n] = ($3 == "nan" ? 1e9 : $3 + 0); c[n] = $7 + 0
        if ($5 != "nan" && $5 + 0 <= 2.0) ok++
        w = ($5 == "nan") ? 1e9 : $5 + 0; if (w > worst) worst = w }
      END {
        printf "| %s | %.3f | %s | %d of %d | %d |\n", name, median(a, n),
               (worst >= 1e9 ? "no trajectory" : sprintf("%.2f", worst)), ok, n, median(c, n)
      }'
  done
} > "$OUT/table.md"
cat "$OUT/table.md"
