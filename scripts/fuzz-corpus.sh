#!/usr/bin/env bash
# Makes the seed corpora of the libFuzzer targets (fuzz/) in DIR (default build/fuzz/corpus):
# one folder per target, from the repository's own files and a few hand-made cases. Plain
# bash and coreutils, so that it runs wherever the build does.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/fuzz/corpus}
rm -rf "$out"
mkdir -p "$out"/{fuzz_ktx2,fuzz_spec_text,fuzz_stroke_image,fuzz_scene_json,fuzz_light_value,fuzz_model_prescan}

# KTX2: the golden file, and it cut short.
cp tests/golden/tiny.ktx2 "$out/fuzz_ktx2/tiny.ktx2"
head -c 120 tests/golden/tiny.ktx2 >"$out/fuzz_ktx2/truncated.ktx2"

# Spec text: the keys of a spec file, one field per seed and a full one.
spec="$out/fuzz_spec_text"
printf 'tone-count=16\nfinest-size=256\nlevel-count=5\nstyle=cross45\nseed=7\n' >"$spec/full.txt"
printf 'tone-curve=explicit\ntone-count=3\ntone-targets=0.2, 0.5,0.8\n' >"$spec/explicit.txt"
printf 'style=custom\nlayer-angles=0,60,120\ncolumn-layers=1,2,4,7\n' >"$spec/custom.txt"
printf '# comment\r\n\r\n level-count = 33 \r\n' >"$spec/crlf.txt"
printf 'stroke-width=0.5\nlength-min=0.3\nlength-max=1\njitter=2.5\n' >"$spec/floats.txt"

# Stroke images: the test texture, a PPM and a tiny PGM.
cp tests/models/rgby.png "$out/fuzz_stroke_image/rgby.png"
printf 'P5\n4 4\n255\n\000\100\200\377\000\100\200\377\000\100\200\377\000\100\200\377' \
  >"$out/fuzz_stroke_image/tiny.pgm"
head -c 64 tests/models/huge.ppm >"$out/fuzz_stroke_image/huge_header.ppm"

# Scene files: the sample scene and the docs' figures.
cp scenes/sample.json "$out/fuzz_scene_json/sample.json"
for f in docs/figures/*.json; do cp "$f" "$out/fuzz_scene_json/$(basename "$f")"; done

# Light and values: the first byte picks the parser (0 light, 1 number, 2 count, 3 numbers,
# 4 colour).
lv="$out/fuzz_light_value"
printf '\000dir:-1,-2,-3:0.8:1,0.9,0.8' >"$lv/dir"
printf '\000point:1,2,3:2:1,1,1:0.5,8' >"$lv/point"
printf '\000spot:0,3,0:0,-1,0:10,20:1.5' >"$lv/spot"
printf '\000dir:3e38,3e38,3e38' >"$lv/overflow"
printf '\0010.25' >"$lv/number"
printf '\002640' >"$lv/count"
printf '\0031,2,3' >"$lv/numbers"
printf '\0040.2,0.4,1' >"$lv/colour"

# Model pre-scan: the test models behind their format byte (0 glTF, 1 GLB, 2 XML, 3 .x,
# 4 OBJ, 5 PLY, 6 STL).
mp="$out/fuzz_model_prescan"
seed() { { printf "\\$(printf '%03o' "$1")"; cat "$2"; } >"$mp/$(basename "$2")"; }
seed 0 tests/models/quad.gltf
seed 0 tests/models/hierarchy.gltf
seed 1 tests/models/quad.glb
seed 2 tests/models/quad.dae
seed 3 tests/models/quad.x
seed 4 tests/models/quad.obj
printf '\005ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n2\n3\n' \
  >"$mp/tiny.ply"
echo "seed corpora in $out"
