#!/usr/bin/env bash
# The main job: dependencies, build, then the sine-tracking experiment run on
# the services (lockstep over Fast DDS on loopback) and its score.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
out=${OUT_DIR:-$root/out/sine}
bash "$root/deploy/install-deps.sh"
BUILD_DIR=$build bash "$root/deploy/build.sh"
cd "$root"
"$build/bin/servo-launch" --system config/system/sim_lockstep.yaml \
  --experiment config/experiments/sine.yaml --out "$out"
echo "results in $out (metrics.json, one CSV a controller)"
