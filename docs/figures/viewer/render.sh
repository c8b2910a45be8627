#!/usr/bin/env bash
# The viewer's pictures in docs/viewer.md, written by hatch-viewer itself under Xvfb on
# lavapipe (dev build), from the repository's root. Default-spec TAMs, baked once and cached.
set -euo pipefail
cd "$(dirname "$0")/../../.."
viewer=build/dev/samples/hatch-viewer/hatch-viewer
run() { xvfb-run -a -s "-screen 0 1400x800x24" "$viewer" --validation --device lavapipe "$@"; }
run --preset fig6_3 --width 1280 --height 720 --frames 3 \
    --script docs/figures/viewer/preset_fig6_3.txt
run --model tests/models/bend.gltf --animation bend --camera-distance 3 --camera-elevation 10 \
    --light=dir:-1,0.2,-0.4:0.55 --ambient 0.05 --double-sided --width 320 --height 240 \
    --hide-ui --frames 21 --script docs/figures/viewer/timeline_gif.txt
cp out/viewer_timeline/recording.gif docs/images/viewer_timeline.gif
run --mesh sphere --style parallel --tone-count 6 --finest-size 64 --level-count 3 --candidates 32 \
    --camera-distance 5 --camera-azimuth 20 --light=dir:-1,0.3,0.6:0.8 --ambient 0.05 \
    --width 720 --height 400 --frames 14 --script docs/figures/viewer/rebake_gif.txt
cp out/viewer_rebake/recording.gif docs/images/viewer_rebake.gif
