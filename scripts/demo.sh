#!/usr/bin/env bash
# Quick start (1): install dependencies, build, plan 3 robots on the shipped example map,
# write the plan (JSON) and its picture.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
mkdir -p out
build/polymtsp info data/warehouse.txt
build/polymtsp solve data/warehouse.txt --robots 3 --solver hgs --seed 1 \
  --out out/warehouse_plan.json --png out/warehouse_plan.png --svg out/warehouse_plan.svg
echo "wrote out/warehouse_plan.json, out/warehouse_plan.png and out/warehouse_plan.svg"
