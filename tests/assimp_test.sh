#!/usr/bin/env bash
# A second real importer: assimp reads every sample's .glb and finds a mesh per part.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$stem.glb" || { bad "$stem: orchidc build failed"; continue; }
  want=$(expected_parts "$doc")
  if ! assimp info "$tmp/$stem.glb" >"$tmp/info" 2>&1; then
    bad "$stem: assimp could not read it"; cat "$tmp/info"; continue
  fi
  got=$(awk '/^Meshes:/ {print $2; exit}' "$tmp/info")
  if [ "$got" = "$want" ]; then ok "$stem: $got meshes"; else bad "$stem: assimp saw $got meshes, wanted $want"; fi
done < <(samples)
finish
