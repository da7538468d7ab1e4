#!/usr/bin/env bash
# A second real importer: assimp reads every sample's .glb and finds a mesh per part.
set -euo pipefail
orchidc=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
while IFS= read -r doc; do
  stem=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$stem.glb"
  # A mesh per component, and per copy: one a mirror makes, three an arrange makes.
  want=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); ops=d.get("operations", [])
print(len(d["components"]) + sum(1 for o in ops if "mirror" in o) + 3 * sum(1 for o in ops if "arrange" in o))' "$doc")
  if ! assimp info "$tmp/$stem.glb" >"$tmp/info" 2>&1; then
    echo "FAIL $stem: assimp could not read it"; cat "$tmp/info"; fail=1; continue
  fi
  got=$(awk '/^Meshes:/ {print $2; exit}' "$tmp/info")
  if [ "$got" = "$want" ]; then echo "ok   $stem: $got meshes"; else echo "FAIL $stem: assimp saw $got meshes, wanted $want"; fail=1; fi
done < <(find "$root/samples" -name '*.json' ! -name '*.ops.json' | sort)
exit $fail
