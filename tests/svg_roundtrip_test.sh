#!/usr/bin/env bash
# Issue 12: an SVG drawing reads as its document says. Every sample, converted to an
# Inkscape SVG by `orchidc convert` and built from that SVG, gives the glTF its JSON
# gives (orchidc compare: vertex order ignored, within its tolerance).
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
for doc in $(samples); do
  name=$(basename "$doc" .json)
  ops=()
  [ -e "${doc%.json}.ops.json" ] && ops=(--ops "${doc%.json}.ops.json")
  if ! "$orchidc" convert "$doc" -o "$tmp/$name.svg" 2>"$tmp/err"; then bad "$name: convert: $(head -2 "$tmp/err")"; continue; fi
  "$orchidc" build "$doc" "${ops[@]}" -o "$tmp/$name-json.glb" 2>"$tmp/err" || { bad "$name: build of the JSON: $(head -2 "$tmp/err")"; continue; }
  if ! "$orchidc" build "$tmp/$name.svg" "${ops[@]}" -o "$tmp/$name-svg.glb" 2>"$tmp/err"; then
    bad "$name: build of its SVG: $(head -3 "$tmp/err")"
    continue
  fi
  "$orchidc" compare "$tmp/$name-json.glb" "$tmp/$name-svg.glb" >"$tmp/out" 2>&1 && ok "$name: its SVG builds the same glTF" ||
    bad "$name: its SVG builds another glTF: $(head -c 300 "$tmp/out")"
done
finish
