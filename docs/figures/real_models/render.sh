#!/usr/bin/env bash
# Measures the public models of docs/real_models.md with hatch-mapping-quality and renders
# its pictures. Needs a build with the tool (default: build/dev; pass another build folder as
# the first argument) and four Debian packages: assimp-testmodels, glmark2-data,
# libcgal-demo (only its mesh data is used: a few .off files unpacked into a temporary folder)
# and flightgear-data-models (AC3D vehicles with texture-atlas UVs, over 10k triangles).
#
# Writes table.txt, table.json and table.md (the page's table) next to this script (768×768 renders, 32 px cells) and
# docs/images/real_models/MODEL_MAPPING.png (256×256 renders of a few models, for the page).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
build=${1:-$root/build/dev}
tool=$build/tools/mapping-quality/hatch-mapping-quality
mappings=${MAPPINGS:-uv,triplanar,field}
[ -x "$tool" ] || { echo "no $tool: build the hatch-mapping-quality target first" >&2; exit 1; }
fg=/usr/share/games/flightgear/Models
for f in /usr/share/assimp/models/Collada/duck.dae /usr/share/glmark2/models/bunny.obj \
         /usr/share/doc/libcgal-dev/data.tar.gz $fg/Geometry/KC-130/KC-130.ac; do
  [ -e "$f" ] || { echo "missing $f: run scripts/install-deps.sh --model-data" >&2; exit 1; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$work" \
  data/meshes/armadillo.off data/meshes/bunny00.off data/meshes/man.off \
  data/meshes/mannequin-devil.off data/meshes/camel.off data/meshes/lion-head.off
cgal=$work/data/meshes

models=(
  /usr/share/assimp/models/Collada/duck.dae       # UVs (texture atlas), 4k triangles
  /usr/share/assimp/models/X/BCN_Epileptic.X      # UVs, skinned (rest pose), 5k triangles
  /usr/share/glmark2/models/cat.3ds               # 14k triangles
  /usr/share/glmark2/models/horse.3ds             # 7k triangles
  /usr/share/glmark2/models/bunny.obj             # Stanford bunny, 70k triangles
  "$cgal/armadillo.off"                           # 52k triangles
  "$cgal/bunny00.off"                             # 75k triangles
  "$cgal/man.off"                                 # 35k triangles
  "$cgal/mannequin-devil.off"                     # 26k triangles
  "$cgal/camel.off"                               # 20k triangles
  "$cgal/lion-head.off"                           # 17k triangles
  $fg/Geometry/A4-F/a4-f-tanker.ac                # UVs (98 % of triangles), 26k triangles
  $fg/Geometry/KC-130/KC-130.ac                   # UVs (97 %), 18k triangles
  $fg/Airport/Pushback/Forklift.ac                # UVs, 23k triangles
  $fg/Airport/Pushback/Goldhofert.ac              # UVs (99.9 %), 22k triangles
)
args=()
for m in "${models[@]}"; do args+=(--model "$m"); done

"$tool" "${args[@]}" --mapping "$mappings" --size 768x768 --cell 32 \
  --json "$work/table.json" > "$work/table.txt"
# The device line differs between machines; keep it, it says what measured the table.
cp "$work/table.txt" "$here/table.txt"
cp "$work/table.json" "$here/table.json"
python3 "$here/table_md.py" "$here/table.json" > "$here/table.md"
cat "$here/table.txt"

pictures=(/usr/share/assimp/models/Collada/duck.dae /usr/share/glmark2/models/bunny.obj
          "$cgal/armadillo.off" "$cgal/mannequin-devil.off" $fg/Geometry/KC-130/KC-130.ac
          $fg/Airport/Pushback/Goldhofert.ac)
pargs=()
for m in "${pictures[@]}"; do pargs+=(--model "$m"); done
"$tool" "${pargs[@]}" --mapping "$mappings" --size 256x256 --cell 32 \
  --images "$root/docs/images/real_models" > /dev/null
du -ch "$root"/docs/images/real_models/*.png | tail -1
