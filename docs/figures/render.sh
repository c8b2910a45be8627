#!/usr/bin/env bash
# Renders the pictures of docs/rendering.md with hatch-render from the scene files here.
# Needs the release build and out/tam.ktx2 (run scripts/bake.sh first) and, for the model
# pictures, Debian's assimp-testmodels package (/usr/share/assimp/models).
set -euo pipefail
cd "$(dirname "$0")"
render=../../build/release/samples/hatch-render/hatch-render
for scene in *.json; do
  "$render" --scene "$scene" >/dev/null
  echo "rendered $scene"
done
