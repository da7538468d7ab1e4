#!/usr/bin/env bash
# A third real importer: three.js's GLTFLoader (pinned in tests/validator/) loads every
# sample's .glb and .gltf in node and finds a mesh per part, each with finite positions
# and normals.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$stem.glb" -o "$tmp/$stem.gltf" || { bad "$stem: orchidc build failed"; continue; }
  want=$(expected_parts "$doc")
  for f in "$tmp/$stem.glb" "$tmp/$stem.gltf"; do
    if ! node "$root/tests/validator/load-three.mjs" "$f" >"$tmp/three" 2>&1; then
      bad "$(basename "$f"): three.js did not load it"; cat "$tmp/three"; continue
    fi
    got=$(sed -n 's/.*: \([0-9]*\) meshes,.*/\1/p' "$tmp/three")
    if [ "$got" = "$want" ]; then ok "$(basename "$f"): $(sed 's/^ok *[^:]*: //' "$tmp/three")"
    else bad "$(basename "$f"): three.js saw $got meshes, wanted $want"; fi
  done
done < <(samples)
finish
