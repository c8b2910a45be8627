#!/usr/bin/env bash
# The main job: bake the default TAM and write the KTX2, the contact sheet and the report
# under out/. Extra arguments go to hatch-bake (see `build/release/samples/hatch-bake/hatch-bake --help`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target hatch-bake
start=$(date +%s%N)
build/release/samples/hatch-bake/hatch-bake --out out "$@"
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "hatch: main job took ${elapsed_ms} ms; outputs are in $(pwd)/out"
