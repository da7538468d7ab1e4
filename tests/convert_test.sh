#!/usr/bin/env bash
# orchidc convert (DESIGN.md section 4): every sample converted to JSON builds the same
# glTF bytes as the sample; converted to SVG and read back, the SVG and its JSON
# conversion build the same glTF bytes, and the SVG the sample's glTF within a nanometre; --ops files are merged; outputs are whole, never
# over the input, and the same bytes on every run.
set -uo pipefail
orchidc=$1 root=$2
. "$root/tests/lib.sh"
while read -r doc; do
  s=$(basename "$doc" .json)
  "$orchidc" build "$doc" -o "$tmp/$s.glb" 2>"$tmp/err" || { bad "$s: the sample does not build: $(cat "$tmp/err")"; continue; }
  "$orchidc" convert "$doc" -o "$tmp/$s.json" 2>"$tmp/err" || { bad "$s: convert to JSON failed: $(cat "$tmp/err")"; continue; }
  "$orchidc" build "$tmp/$s.json" -o "$tmp/$s-json.glb" && cmp -s "$tmp/$s.glb" "$tmp/$s-json.glb" &&
    ok "$s: its JSON conversion builds the same glTF bytes" || bad "$s: its JSON conversion builds another glTF"
  "$orchidc" convert "$tmp/$s.json" -o "$tmp/$s-again.json" && cmp -s "$tmp/$s.json" "$tmp/$s-again.json" &&
    ok "$s: the conversion converted again is the same bytes" || bad "$s: converting the conversion changed it"
  "$orchidc" convert "$doc" -o "$tmp/$s.svg" 2>"$tmp/err" || { bad "$s: convert to SVG failed: $(cat "$tmp/err")"; continue; }
  "$orchidc" build "$tmp/$s.svg" -o "$tmp/$s-svg.glb" 2>"$tmp/err" || { bad "$s: the SVG does not build: $(cat "$tmp/err")"; continue; }
  "$orchidc" convert "$tmp/$s.svg" -o "$tmp/$s-svg.json" 2>"$tmp/err" || { bad "$s: SVG to JSON failed: $(cat "$tmp/err")"; continue; }
  "$orchidc" build "$tmp/$s-svg.json" -o "$tmp/$s-svg-json.glb" && cmp -s "$tmp/$s-svg.glb" "$tmp/$s-svg-json.glb" &&
    ok "$s: the SVG and its JSON conversion build the same glTF bytes" || bad "$s: the SVG and its JSON conversion differ"
  "$orchidc" compare "$tmp/$s.glb" "$tmp/$s-svg.glb" --tolerance 1e-9 >"$tmp/out" 2>&1 &&
    ok "$s: the SVG builds the sample's glTF" || bad "$s: the SVG builds another flower: $(cat "$tmp/out")"
done < <(samples)

# The drawings among the samples (SVG, as Inkscape saved them): their JSON conversion builds
# the same glTF bytes, and that JSON converted back to SVG builds them too.
while read -r svg; do
  s=$(basename "$svg" .svg)
  "$orchidc" build "$svg" -o "$tmp/$s.glb" 2>"$tmp/err" || { bad "$s: the drawing does not build: $(cat "$tmp/err")"; continue; }
  "$orchidc" convert "$svg" -o "$tmp/$s.json" 2>"$tmp/err" || { bad "$s: convert to JSON failed: $(cat "$tmp/err")"; continue; }
  "$orchidc" build "$tmp/$s.json" -o "$tmp/$s-json.glb" && cmp -s "$tmp/$s.glb" "$tmp/$s-json.glb" &&
    ok "$s: the drawing's JSON conversion builds the same glTF bytes" || bad "$s: the drawing's JSON conversion builds another glTF"
  "$orchidc" convert "$tmp/$s.json" -o "$tmp/$s-back.svg" && "$orchidc" build "$tmp/$s-back.svg" -o "$tmp/$s-back.glb" &&
    cmp -s "$tmp/$s.glb" "$tmp/$s-back.glb" &&
    ok "$s: converted back to SVG it builds the same glTF bytes" || bad "$s: converted back to SVG it builds another glTF"
done < <(find "$root/samples" -name '*.svg' | sort)

# Every document unit round-trips exactly: a sample in px (whose page the SVG states in px,
# read back as its number, not through millimetres) and in cm, JSON -> SVG -> JSON, builds
# the same glTF bytes as the JSON it came from.
for u in px cm; do
  python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["units"] = sys.argv[2]; json.dump(d, open(sys.argv[3], "w"))' \
    "$root/samples/cattleya.json" "$u" "$tmp/cat-$u.json"
  "$orchidc" convert "$tmp/cat-$u.json" -o "$tmp/cat-$u.svg" && "$orchidc" convert "$tmp/cat-$u.svg" -o "$tmp/cat-$u-back.json" &&
    "$orchidc" build "$tmp/cat-$u.json" -o "$tmp/cat-$u.glb" && "$orchidc" build "$tmp/cat-$u-back.json" -o "$tmp/cat-$u-back.glb" &&
    "$orchidc" build "$tmp/cat-$u.svg" -o "$tmp/cat-$u-svg.glb" &&
    cmp -s "$tmp/cat-$u.glb" "$tmp/cat-$u-back.glb" && cmp -s "$tmp/cat-$u.glb" "$tmp/cat-$u-svg.glb" &&
    ok "a $u document through SVG and back builds the same glTF bytes" || bad "a $u document through SVG and back builds another glTF"
done
# A viewBox alone is px: its centre, the head, is the viewBox's own number.
printf '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">\n<circle cx="5" cy="5" r="3"/>\n</svg>\n' >"$tmp/vb.svg"
"$orchidc" convert "$tmp/vb.svg" -o "$tmp/vb.json" && grep -q '"head": \[50, -50\]' "$tmp/vb.json" &&
  ok "a viewBox-only drawing's head is exactly its centre" || bad "viewBox-only head: $(grep -o '"head": [^]]*' "$tmp/vb.json")"

doc=$root/samples/phalaenopsis.json ops=$root/samples/phalaenopsis.ops.json
expect_exit "--ops files are merged into the written document" 0 "$orchidc" convert "$doc" --ops "$ops" -o "$tmp/merged.json"
n=$(python3 -c 'import json, sys; print(len(json.load(open(sys.argv[1])).get("operations", [])))' "$tmp/merged.json")
want=$(python3 -c 'import json, sys; print(sum(len(json.load(open(f)).get("operations", [])) for f in sys.argv[1:]))' "$doc" "$ops")
[ "$n" = "$want" ] && ok "the written document has the document's and the file's $want operations" || bad "$n operations written, wanted $want"
"$orchidc" build "$doc" --ops "$ops" -o "$tmp/with-ops.glb" && "$orchidc" build "$tmp/merged.json" -o "$tmp/merged.glb" &&
  cmp -s "$tmp/with-ops.glb" "$tmp/merged.glb" && ok "it builds as the document with its --ops" || bad "the merged document builds another glTF"

"$orchidc" convert "$doc" -o "$tmp/a.svg" && "$orchidc" convert "$doc" -o "$tmp/b.svg" && cmp -s "$tmp/a.svg" "$tmp/b.svg" &&
  ok "the same SVG bytes on every run" || bad "two conversions to SVG differ"

cp "$doc" "$tmp/self.json"
expect_exit "an output that is the input is refused" 64 "$orchidc" convert "$tmp/self.json" -o "$tmp/./self.json"
cmp -s "$doc" "$tmp/self.json" && ok "the input is untouched" || bad "the input was changed"
expect_exit "an output of another format is a usage error" 64 "$orchidc" convert "$doc" -o "$tmp/a.txt"
grep -q "write .json" "$tmp/err" && ok "it says which formats it writes" || bad "no formats named: $(cat "$tmp/err")"
# Extensions in any case (Windows and macOS names ignore it), in convert as in build.
expect_exit "convert writes .SVG" 0 "$orchidc" convert "$doc" -o "$tmp/UPPER.SVG"
cmp -s "$tmp/a.svg" "$tmp/UPPER.SVG" && ok ".SVG is the same SVG as .svg" || bad ".SVG wrote something else"
expect_exit "convert writes .Json" 0 "$orchidc" convert "$tmp/UPPER.SVG" -o "$tmp/UPPER.Json"
head -c 1 "$tmp/UPPER.Json" | grep -q "{" && ok ".Json is JSON" || bad ".Json is not JSON"
expect_exit "build writes .GLB and .GLTF" 0 "$orchidc" build "$doc" -o "$tmp/UPPER.GLB" -o "$tmp/UPPER.GLTF"
[ "$(head -c 4 "$tmp/UPPER.GLB")" = glTF ] && head -c 1 "$tmp/UPPER.GLTF" | grep -q "{" &&
  ok ".GLB is binary glTF and .GLTF text" || bad ".GLB or .GLTF is not what its extension says"
echo old >"$tmp/keep.svg"
expect_exit "bad data is a data error" 65 "$orchidc" convert "$root/tests/data/bad/unknown-keys-and-kinds.json" -o "$tmp/keep.svg"
[ "$(cat "$tmp/keep.svg")" = old ] && ok "a failed conversion leaves the old output untouched" || bad "a failed conversion clobbered the output"
expect_exit "an output in a missing folder cannot be created" 73 "$orchidc" convert "$doc" -o "$tmp/no/such/a.json"
expect_exit "convert --help succeeds" 0 "$orchidc" convert --help
grep -q "inkscape:\|Inkscape" "$tmp/out" && grep -q "\.svg" "$tmp/out" && grep -q "\.json" "$tmp/out" && grep -q "Example" "$tmp/out" &&
  ok "convert --help names both directions with examples" || bad "convert --help: $(cat "$tmp/out")"
finish
