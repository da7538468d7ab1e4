#!/usr/bin/env bash
# `orchidc schema` accepts every sample, and refuses a document with an unknown key
# (so the check can fail); ajv and `orchidc check` agree at every limit the schema states
# (schema_boundaries.py lists the fields).
set -euo pipefail
orchidc=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$orchidc" schema >"$tmp/schema.json"
[ -d "$root/tests/validator/node_modules/ajv" ] || (cd "$root/tests/validator" && npm ci --no-audit --no-fund --loglevel=error)
mapfile -t docs < <(find "$root/samples" -name '*.json' | sort)
node "$root/tests/validator/validate-schema.js" "$tmp/schema.json" "${docs[@]}"
if node "$root/tests/validator/validate-schema.js" "$tmp/schema.json" "$root/tests/data/bad/unknown-keys-and-kinds.json" >"$tmp/log"; then
  echo "FAIL: the schema accepted a document with unknown keys"; exit 1
fi
echo "ok: the schema refuses unknown keys"
# The schema and the reader agree on what a rotate is: yaw and pitch, or a trackball.
for body in '{"component": "c"}' '{"component": "c", "yaw": 5, "trackball": {"from": [0, 1], "to": [1, 1]}}'; do
  printf '{"format": "orchid/1", "components": [{"id": "c", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}],
  "operations": [{"rotate": %s}]}\n' "$body" >"$tmp/rotate.json"
  if node "$root/tests/validator/validate-schema.js" "$tmp/schema.json" "$tmp/rotate.json" >"$tmp/log"; then
    echo "FAIL: the schema accepted the rotate $body"; exit 1
  fi
  if "$orchidc" check "$tmp/rotate.json" >"$tmp/log" 2>&1; then
    echo "FAIL: orchidc check accepted the rotate $body"; exit 1
  fi
done
echo "ok: the schema and the reader refuse a rotate with neither or both forms"
# At, just inside and just outside every limit, ajv's verdict is the reader's.
python3 "$root/tests/schema_boundaries.py" "$orchidc" "$tmp/schema.json" "$root/tests/validator/validate-schema.js" "$tmp/boundaries"
