#!/usr/bin/env bash
# Hostile-input check through the CLI: seeded mutants of MRPT's SENA rawlog
# (as shipped, gzip, and unpacked) run through slam_rawlog.yaml, and seeded
# mutants of every shipped pipeline run with `wallslam run` (sim pipelines
# stopped after --max-seconds). Each run is classed by how it ended:
#   ran      exit 0
#   refused  exit 1 or 2 and the last stderr line is one "wallslam: error: ..." line
#   crash    killed by a signal, or any other exit
#   hang     still running after TIMEOUT seconds
# Writes OUT/mutants.csv (kind, seed, class, exit, mutation, last stderr line)
# and prints the counts; exits non-zero on any crash or hang.
#   scripts/mutants.sh [OUT]   (default out/mutants)
#   RAWLOG_MUTANTS=1000 YAML_MUTANTS=1000 SEED=1 JOBS=2 TIMEOUT=120 MAX_SECONDS=30 BUILD=build
set -uo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out/mutants}"
BUILD="${BUILD:-build}"
RAWLOG_MUTANTS="${RAWLOG_MUTANTS:-1000}"
YAML_MUTANTS="${YAML_MUTANTS:-1000}"
SEED="${SEED:-1}"
JOBS="${JOBS:-2}"
TIMEOUT="${TIMEOUT:-120}"
MAX_SECONDS="${MAX_SECONDS:-30}"
CLI="$(pwd)/$BUILD/bin/wallslam"
MUTATE="$(pwd)/$BUILD/bin/wallslam_mutate"
SENA="/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"

for tool in "$CLI" "$MUTATE"; do
  if [ ! -x "$tool" ]; then
    echo "mutants: $tool not built (run make first)" >&2
    exit 2
  fi
done
if [ ! -f "$SENA" ]; then
  echo "mutants: MRPT's SENA rawlog is not installed (mrpt-common); run scripts/install-deps.sh" >&2
  exit 2
fi

rm -rf "$OUT"
mkdir -p "$OUT/runs"
# The pipelines, with the worlds and robots they include, in a copy the
# mutants live in (relative paths resolve as in share/).
cp -r share "$OUT/share"
cp "$SENA" "$OUT/sena.rawlog.gz"
gzip -dc "$SENA" > "$OUT/sena.rawlog"
mapfile -t PIPELINES < <(cd "$OUT/share/pipelines" && ls *.yaml | sort)

# one_run KIND INDEX: makes mutant INDEX of KIND, runs it, prints a CSV row.
one_run() {
  local kind="$1" i="$2" s=$((SEED * 1000003 + $2)) dir="$OUT/runs/$1_$2" mutation rc cls last
  mkdir -p "$dir"
  if [ "$kind" = rawlog ]; then
    local base="$OUT/sena.rawlog"
    [ $((i % 2)) -eq 1 ] && base="$OUT/sena.rawlog.gz"
    mutation=$("$MUTATE" --bytes "$s" "$base" "$dir/in.rawlog")
    timeout -k 5 "$TIMEOUT" "$CLI" run share/pipelines/slam_rawlog.yaml --var RAWLOG="$dir/in.rawlog" \
      --var ODOMETRY=coarse --out "$dir/out" -q > /dev/null 2> "$dir/stderr"
    rc=$?
  else
    local name="${PIPELINES[$((i % ${#PIPELINES[@]}))]}"
    local file="$OUT/share/pipelines/mutant_${i}_$name"
    mutation="$name: $("$MUTATE" --text "$s" "$OUT/share/pipelines/$name" "$file")"
    timeout -k 5 "$TIMEOUT" "$CLI" run "$file" --var RAWLOG="$OUT/sena.rawlog.gz" --var ODOMETRY=coarse \
      --max-seconds "$MAX_SECONDS" --out "$dir/out" -q > /dev/null 2> "$dir/stderr"
    rc=$?
    rm -f "$file"
  fi
  last=$(grep -av '^\s*$' "$dir/stderr" | tail -n 1 | tr -d '\r' | cut -c1-300)
  if [ "$rc" -eq 0 ]; then cls=ran
  elif [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then cls=hang
  elif { [ "$rc" -eq 1 ] || [ "$rc" -eq 2 ]; } && [[ "$last" == "wallslam: error: "* ]]; then cls=refused
  else cls=crash
  fi
  [ "$cls" = ran ] || [ "$cls" = refused ] && rm -rf "$dir"
  printf '%s,%s,%s,%s,"%s","%s"\n' "$kind" "$i" "$cls" "$rc" "${mutation//\"/\'}" "${last//\"/\'}"
}
export -f one_run
export OUT SEED TIMEOUT MAX_SECONDS CLI MUTATE
export PIPELINES_LIST="${PIPELINES[*]}"

run_all() {
  local kind="$1" n="$2"
  seq 0 $((n - 1)) | xargs -P "$JOBS" -I{} bash -c 'read -r -a PIPELINES <<< "$PIPELINES_LIST"; one_run '"$kind"' {}'
}

echo "kind,seed,class,exit,mutation,last_stderr_line" > "$OUT/mutants.csv"
run_all rawlog "$RAWLOG_MUTANTS" >> "$OUT/mutants.csv"
run_all yaml "$YAML_MUTANTS" >> "$OUT/mutants.csv"

bad=0
for kind in rawlog yaml; do
  line="mutants $kind:"
  for cls in ran refused crash hang; do
    n=$(grep -ac "^$kind,[0-9]*,$cls," "$OUT/mutants.csv")
    line="$line $n $cls"
    if [ "$cls" = crash ] || [ "$cls" = hang ]; then bad=$((bad + n)); fi
  done
  echo "$line"
done
if [ "$bad" -gt 0 ]; then
  echo "mutants: $bad crashes or hangs; see $OUT/mutants.csv and $OUT/runs/" >&2
  exit 1
fi
