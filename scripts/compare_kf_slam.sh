#!/bin/sh
# wallslam's ekf beside MRPT's kf-slam app (2-D range-bearing EKF) on the same
# rawlog: robot path and landmark errors against the shipped ground truth,
# and the time of each whole run.
#   scripts/compare_kf_slam.sh [OUT_DIR]
# Needs the built tree (make build) and mrpt-apps / mrpt-common.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-out/compare_kf_slam}
datasets=/usr/share/mrpt/datasets
config=/usr/share/mrpt/config_files/kf-slam/EKF-SLAM_test_2d.ini
rawlog=$datasets/kf-slam_demo.rawlog
gt_path=$datasets/kf-slam_demo_ground_truth_robot_path.txt
gt_landmarks=$datasets/kf-slam_demo_ground_truth.txt
wallslam=$here/build/bin/wallslam
for f in "$config" "$rawlog" "$gt_path" "$gt_landmarks"; do
  [ -f "$f" ] || { echo "compare_kf_slam: $f is missing (install mrpt-apps and mrpt-common)" >&2; exit 1; }
done
command -v kf-slam >/dev/null || { echo "compare_kf_slam: kf-slam not found (install mrpt-apps)" >&2; exit 1; }
mkdir -p "$out/mrpt"
out=$(cd "$out" && pwd)

# MRPT: its own 2-D configuration, without the live window, a pose file per step.
sed -e 's/^SHOW_3D_LIVE.*/SHOW_3D_LIVE = false/' \
    -e 's/^SAVE_LOG_FREQUENCY.*/SAVE_LOG_FREQUENCY=1/' \
    -e "s|^ground_truth_file=.*|ground_truth_file=$gt_landmarks|" \
    -e "s|^ground_truth_file_robot=.*|ground_truth_file_robot=$gt_path|" \
    -e "s|^logOutput_dir=.*|logOutput_dir=$out/mrpt/log|" "$config" > "$out/mrpt/kf-slam.ini"
(cd "$out/mrpt" && kf-slam kf-slam.ini "$rawlog" < /dev/null > kf-slam.txt 2>&1)
# Timed again without its log files.
sed -e 's/^SAVE_LOG_FREQUENCY=.*/SAVE_LOG_FREQUENCY=1000000/' -e "s|^logOutput_dir=.*|logOutput_dir=$out/mrpt/log-timed|" "$out/mrpt/kf-slam.ini" > "$out/mrpt/kf-slam-nolog.ini"
start=$(date +%s.%N)
(cd "$out/mrpt" && kf-slam kf-slam-nolog.ini "$rawlog" < /dev/null > kf-slam-nolog.txt 2>&1)
end=$(date +%s.%N)
mrpt_s=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')
# Its path: robot_pose_<k>.txt holds x, y, phi after step k, which is line
# k + 1 (from 0) of the ground-truth path (line 0 is the start); wallslam's
# k-th pose is line k (its first pose is the start). Checked on the straight
# stretches, where the two paths and the truth advance 0.2 m a step.
k=0
: > "$out/mrpt/path.tum"
for f in $(ls "$out/mrpt/log"/robot_pose_*.txt | sort); do
  set -- $(cat "$f")
  awk -v k="$k" -v x="$1" -v y="$2" -v p="$3" 'BEGIN { printf "%.6f %.9f %.9f 0 0 0 %.9f %.9f\n", 1577836800 + 0.1 * (k + 1), x, y, sin(p / 2), cos(p / 2) }' >> "$out/mrpt/path.tum"
  k=$((k + 1))
done
mrpt_landmark_err=$(sed -n 's/.*Mean Error: \([0-9.e+-]*\) meters.*/\1/p' "$out/mrpt/kf-slam.txt")

# wallslam, the same file.
start=$(date +%s.%N)
"$wallslam" run "$here/share/pipelines/kf_slam_rawlog.yaml" --var RAWLOG="$rawlog" --out "$out/wallslam" -q
end=$(date +%s.%N)
ours_s=$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')

eval_path() {
  "$wallslam" eval --est "$1" --gt-mrpt-path "$gt_path" --gt-period 0.1 --gt-offset "$2" --align none |
    sed -n 's/.*"\(ate_rmse_m\|ate_max_m\)": \([0-9.e+-]*\).*/\2/p' | tr '\n' ' '
}
ours_path=$(eval_path "$out/wallslam/slam.tum" 0)
mrpt_path=$(eval_path "$out/mrpt/path.tum" 1)
ours_landmark_err=$("$wallslam" eval --map "$out/wallslam/map.json" --landmarks "$gt_landmarks" |
  sed -n 's/.*"landmark_err_mean_m": \([0-9.e+-]*\).*/\1/p')
steps=$(wc -l < "$out/wallslam/slam.tum")

printf '%-22s %14s %14s %18s %12s\n' "" "path ATE [m]" "path max [m]" "landmark mean [m]" "run [s]"
set -- $mrpt_path
printf '%-22s %14.4f %14.4f %18.5f %12.3f\n' "MRPT kf-slam (2-D)" "$1" "$2" "$mrpt_landmark_err" "$mrpt_s"
set -- $ours_path
printf '%-22s %14.4f %14.4f %18.5f %12.3f\n' "wallslam ekf" "$1" "$2" "$ours_landmark_err" "$ours_s"
echo "($steps steps; whole-process wall times, start-up included, neither writing per-step logs)"
