#!/usr/bin/env bash
# `orchidc schema` accepts every sample, and refuses a document with an unknown key
# (so the check can fail).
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
