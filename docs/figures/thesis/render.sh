#!/usr/bin/env bash
# Renders the thesis reproductions of docs/thesis_figures.md with hatch-render from the scene
# files here (release build). Their TAMs are default-spec bakes, baked once and cached
# (hatch-render's TAM cache).
set -euo pipefail
cd "$(dirname "$0")"
render=../../../build/release/samples/hatch-render/hatch-render
for scene in *.json; do
  "$render" --scene "$scene" >/dev/null
  echo "rendered $scene"
done
