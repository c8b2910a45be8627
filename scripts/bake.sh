#!/usr/bin/env bash
# The main job: bake the default TAM and write the KTX2, the contact sheet and the report
# under out/, then render the sample scene (scenes/sample.json) hatched with that TAM to
# out/sample.png. Extra arguments go to hatch-bake (see
# `build/release/samples/hatch-bake/hatch-bake --help`); the scene reads out/tam.ktx2.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target hatch-bake hatch-render
start=$(date +%s%N)
build/release/samples/hatch-bake/hatch-bake --out out "$@"
build/release/samples/hatch-render/hatch-render --scene scenes/sample.json
elapsed_ms=$(( ($(date +%s%N) - start) / 1000000 ))
echo "hatch: main job took ${elapsed_ms} ms; outputs are in $(pwd)/out"
echo "hatch: sample scene image: $(pwd)/out/sample.png"
