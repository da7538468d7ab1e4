#!/usr/bin/env bash
# The Khronos glTF validator on every sample's output, .gltf and .glb: 0 errors, 0 warnings.
set -euo pipefail
orchidc=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
files=()
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$stem.gltf" -o "$tmp/$stem.glb"
  files+=("$tmp/$stem.gltf" "$tmp/$stem.glb")
done < <(find "$root/samples" -name '*.json' ! -name '*.ops.json' | sort)
"$root/scripts/validate-gltf" "${files[@]}"
