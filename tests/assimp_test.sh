#!/usr/bin/env bash
# A second real importer: assimp reads every sample's .glb and finds a mesh per component.
set -euo pipefail
orchidc=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$stem.glb"
  want=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["components"]))' "$doc")
  if ! assimp info "$tmp/$stem.glb" >"$tmp/info" 2>&1; then
    echo "FAIL $stem: assimp could not read it"; cat "$tmp/info"; fail=1; continue
  fi
  got=$(awk '/^Meshes:/ {print $2; exit}' "$tmp/info")
  if [ "$got" = "$want" ]; then echo "ok   $stem: $got meshes"; else echo "FAIL $stem: assimp saw $got meshes, wanted $want"; fail=1; fi
done < <(find "$root/samples" -name '*.json' ! -name '*.ops.json' | sort)
exit $fail
