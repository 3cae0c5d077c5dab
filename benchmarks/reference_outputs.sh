#!/usr/bin/env bash
# Write the results of the shipped configs into DIR, for comparing two versions of cw bit for bit
# with benchmarks/same_results.py (a refactoring must leave every one of them identical).
#   benchmarks/reference_outputs.sh DIR [CW]
set -euo pipefail
out=$1; cw=${2:-cw}
mkdir -p "$out"
$cw sweep configs/tower.yaml -o "$out/tower.h5" --no-progress
$cw sweep configs/ground.yaml -o "$out/ground.h5" --no-progress
$cw sweep configs/comfort_ground.yaml -o "$out/comfort_ground.h5" --no-progress
$cw sweep configs/fragility_tower.yaml -o "$out/fragility_tower.h5" --no-progress
$cw run configs/ground.yaml -o "$out/run_ground.h5"
$cw run configs/ground.yaml --set road.kind=plane --set "vehicle.speed=80 km/h" -o "$out/run_plane.h5"
$cw run configs/bridge_buffeting.yaml -o "$out/bridge_alone.h5"
$cw run configs/bridge_crossing.yaml -o "$out/crossing.h5"
$cw run configs/tower_crossing.yaml -o "$out/tower_crossing.h5"
$cw wind configs/comfort_ground.yaml -o "$out/wind.h5"
$cw road configs/ground.yaml --set road.kind=plane -o "$out/road.h5"
$cw bridge modes configs/bridge.yaml -o "$out/modes.h5"
